# riskpath suite scenario start-state-013 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (45.533341, -0.609705) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [45.533341, -0.609705]
    peak: 2.617023
    decay: 0.0705658
risk_distance: edge
corridor: {left_m: 0, right_m: 11.475439}
vehicle:
  wheelbase_m: 1.913542
  max_lateral_accel_g: 0.631909
  speed_mps: 1.496368
  radius_m: 1.053999
  max_heading_deg: 44.399455
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 78.104866
start_state: {offset_m: 0, heading_deg: 29.892909, curvature: 0.1545584}
