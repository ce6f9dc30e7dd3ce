# riskpath suite scenario envelope-061 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (38.127136, -3.875126) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [38.127136, -3.875126]
    peak: 1.401905
    decay: 0.3335713
risk_distance: edge
vehicle:
  wheelbase_m: 2.625817
  max_lateral_accel_g: 0.664382
  speed_mps: 9.957337
  radius_m: 1.66812
  max_heading_deg: 55.548609
  curvature_model: lateral_accel
