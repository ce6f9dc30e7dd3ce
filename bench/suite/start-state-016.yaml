# riskpath suite scenario start-state-016 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (27.06901, 0.663059) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [27.06901, 0.663059]
    peak: 4.458117
    decay: 0.0648123
risk_distance: edge
vehicle:
  wheelbase_m: 2.54972
  max_lateral_accel_g: 0.386597
  speed_mps: 2.162475
  radius_m: 3.445405
  max_heading_deg: 23.367085
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 141.032769
start_state: {offset_m: 0, heading_deg: 3.732044, curvature: -0.0768352}
