# riskpath suite scenario start-state-001 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (26.179987, 2.534883) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [26.179987, 2.534883]
    peak: 0.943284
    decay: 0.0737235
risk_distance: edge
corridor: {left_m: 18.160619, right_m: 13.965203}
vehicle:
  wheelbase_m: 2.85992
  max_lateral_accel_g: 0.288503
  speed_mps: 8.704366
  radius_m: 1.440602
  max_heading_deg: 57.109138
  curvature_model: paper
  max_steer_rate_deg_s: 165.684174
start_state: {offset_m: 0, heading_deg: -10.983857, curvature: -0.017697}
