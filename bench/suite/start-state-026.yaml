# riskpath suite scenario start-state-026 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (38.674219, -7.044789) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [38.674219, -7.044789]
    peak: 3.013183
    decay: 0.2466752
risk_distance: edge
corridor: {left_m: 25.31613, right_m: 20.946133}
vehicle:
  wheelbase_m: 2.18328
  max_lateral_accel_g: 0.515873
  speed_mps: 11.482866
  radius_m: 3.751655
  max_heading_deg: 40.969304
  curvature_model: paper
start_state: {offset_m: 0, heading_deg: -4.213095, curvature: -0.0153244}
