# riskpath suite scenario start-state-004 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (7.878801, -6.27648) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.878801, -6.27648]
    peak: 0.285666
    decay: 0.1542229
risk_distance: center
vehicle:
  wheelbase_m: 1.142387
  max_lateral_accel_g: 0.545773
  speed_mps: 14.073031
  radius_m: 3.602532
  max_heading_deg: 37.649912
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 145.364442
start_state: {offset_m: -2.750346, heading_deg: -21.645464, curvature: -0.0177879}
