# riskpath suite scenario start-state-024 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (59.957202, 5.947645) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [59.957202, 5.947645]
    peak: 4.074845
    decay: 0.0545921
risk_distance: edge
vehicle:
  wheelbase_m: 1.866491
  max_lateral_accel_g: 0.156789
  speed_mps: 2.872168
  radius_m: 2.584292
  max_heading_deg: 49.58862
  curvature_model: lateral_accel
start_state: {offset_m: 2.581134, heading_deg: 11.660937, curvature: -0.0925307}
