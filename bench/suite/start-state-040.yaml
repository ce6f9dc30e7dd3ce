# riskpath suite scenario start-state-040 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (44.700015, 1.834857) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [44.700015, 1.834857]
    peak: 7.268214
    decay: 0.041924
risk_distance: edge
corridor: {left_m: 0, right_m: 6.617879}
vehicle:
  wheelbase_m: 2.168955
  max_lateral_accel_g: 0.197782
  speed_mps: 2.667831
  radius_m: 3.375596
  max_heading_deg: 29.403602
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 112.346071
start_state: {offset_m: 0, heading_deg: -11.505186, curvature: -0.1383365}
