# riskpath suite scenario start-state-030 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (6.486189, 1.888941) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.486189, 1.888941]
    peak: 3.946527
    decay: 0.0134322
risk_distance: edge
corridor: {left_m: 0, right_m: 11.72396}
vehicle:
  wheelbase_m: 1.531571
  max_lateral_accel_g: 0.109669
  speed_mps: 5.291249
  radius_m: 2.993641
  max_heading_deg: 26.693446
  curvature_model: lateral_accel
start_state: {offset_m: 0, heading_deg: -19.079906, curvature: 0.0085747}
