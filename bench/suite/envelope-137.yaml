# riskpath suite scenario envelope-137 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (50.19637, 6.523917) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [50.19637, 6.523917]
    peak: 3.315717
    decay: 0.0596645
risk_distance: edge
vehicle:
  wheelbase_m: 2.177271
  max_lateral_accel_g: 0.567807
  speed_mps: 2.037666
  radius_m: 1.658001
  max_heading_deg: 53.37589
  curvature_model: paper
