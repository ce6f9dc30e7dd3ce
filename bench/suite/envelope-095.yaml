# riskpath suite scenario envelope-095 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (50.463978, -6.061676) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [50.463978, -6.061676]
    peak: 9.186398
    decay: 0.0934219
risk_distance: edge
vehicle:
  wheelbase_m: 1.458099
  max_lateral_accel_g: 0.345585
  speed_mps: 6.159978
  radius_m: 2.957494
  max_heading_deg: 35.658415
  curvature_model: lateral_accel
