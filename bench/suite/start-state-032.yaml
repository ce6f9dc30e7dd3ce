# riskpath suite scenario start-state-032 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (42.176054, -3.83271) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [42.176054, -3.83271]
    peak: 0.176591
    decay: 0.1640144
risk_distance: edge
vehicle:
  wheelbase_m: 3.585318
  max_lateral_accel_g: 0.645469
  speed_mps: 10.49987
  radius_m: 2.161124
  max_heading_deg: 31.773388
  curvature_model: paper
start_state: {offset_m: 0.620004, heading_deg: 21.32755, curvature: -0.010223}
