# riskpath suite scenario envelope-142 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (12.071676, -0.781905) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [12.071676, -0.781905]
    peak: 0.122589
    decay: 0.1748491
risk_distance: edge
corridor: {left_m: 26.50002, right_m: 21.872213}
vehicle:
  wheelbase_m: 1.961615
  max_lateral_accel_g: 0.122666
  speed_mps: 6.955981
  radius_m: 1.040721
  max_heading_deg: 58.556212
  curvature_model: paper
