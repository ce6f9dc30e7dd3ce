# riskpath suite scenario envelope-162 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (61.025795, 9.338892) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [61.025795, 9.338892]
    peak: 3.065697
    decay: 0.0313845
risk_distance: edge
vehicle:
  wheelbase_m: 1.768477
  max_lateral_accel_g: 0.432783
  speed_mps: 3.317811
  radius_m: 3.255742
  max_heading_deg: 36.538614
  curvature_model: lateral_accel
