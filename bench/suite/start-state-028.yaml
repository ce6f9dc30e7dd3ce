# riskpath suite scenario start-state-028 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (22.379283, 5.280276) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [22.379283, 5.280276]
    peak: 0.231131
    decay: 0.1099039
risk_distance: edge
corridor: {left_m: 26.398042, right_m: 11.896882}
vehicle:
  wheelbase_m: 3.88509
  max_lateral_accel_g: 0.64874
  speed_mps: 7.471458
  radius_m: 2.822421
  max_heading_deg: 48.677336
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 84.306112
start_state: {offset_m: -1.664549, heading_deg: 19.62217, curvature: -0.0435373}
