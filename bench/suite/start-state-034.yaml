# riskpath suite scenario start-state-034 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (9.053911, -4.348624) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.053911, -4.348624]
    peak: 0.72086
    decay: 0.0874545
risk_distance: center
vehicle:
  wheelbase_m: 2.587652
  max_lateral_accel_g: 0.278948
  speed_mps: 6.297238
  radius_m: 2.800017
  max_heading_deg: 25.304113
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 81.995899
start_state: {offset_m: -0.885267, heading_deg: -5.206054, curvature: -0.0502463}
