# riskpath suite scenario envelope-131 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (4.441897, 9.525895) m; the best-known value is in best_known.json.
frame: local
start: [230.849328, -86.341355]
heading_deg: -127.340812
risks:
  - position: [235.728556, -95.650827]
    peak: 5.980029
    decay: 0.0735034
risk_distance: center
vehicle:
  wheelbase_m: 2.997373
  max_lateral_accel_g: 0.152137
  speed_mps: 5.793764
  radius_m: 2.846534
  max_heading_deg: 28.056125
  curvature_model: paper
