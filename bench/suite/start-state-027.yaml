# riskpath suite scenario start-state-027 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (40.6333, -1.404556) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [40.6333, -1.404556]
    peak: 0.710105
    decay: 0.0228191
risk_distance: center
vehicle:
  wheelbase_m: 1.06872
  max_lateral_accel_g: 0.24853
  speed_mps: 11.511434
  radius_m: 3.992737
  max_heading_deg: 30.379877
  curvature_model: lateral_accel
start_state: {offset_m: 1.418553, heading_deg: 6.452724, curvature: -0.0114571}
