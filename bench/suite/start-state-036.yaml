# riskpath suite scenario start-state-036 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (49.196688, 5.934393) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [49.196688, 5.934393]
    peak: 9.039182
    decay: 0.0362615
risk_distance: edge
vehicle:
  wheelbase_m: 3.095024
  max_lateral_accel_g: 0.235015
  speed_mps: 7.926961
  radius_m: 0.791098
  max_heading_deg: 55.879788
  curvature_model: lateral_accel
start_state: {offset_m: 0, heading_deg: 8.533638, curvature: 0.0186674}
