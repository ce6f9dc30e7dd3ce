# riskpath suite scenario envelope-075 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (49.04858, 5.586383) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [49.04858, 5.586383]
    peak: 0.53642
    decay: 0.2386721
risk_distance: edge
vehicle:
  wheelbase_m: 2.106326
  max_lateral_accel_g: 0.755929
  speed_mps: 11.986689
  radius_m: 3.705601
  max_heading_deg: 50.972939
  curvature_model: lateral_accel
