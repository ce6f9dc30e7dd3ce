# riskpath suite scenario start-state-007 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (6.383608, -3.352338) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.383608, -3.352338]
    peak: 8.409117
    decay: 0.0243063
risk_distance: edge
corridor: {left_m: 9.617109, right_m: 14.097087}
vehicle:
  wheelbase_m: 3.776732
  max_lateral_accel_g: 0.217164
  speed_mps: 1.782832
  radius_m: 1.488602
  max_heading_deg: 51.567806
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 130.06339
start_state: {offset_m: 1.953528, heading_deg: -5.564107, curvature: 0.1155995}
