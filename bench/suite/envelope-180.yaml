# riskpath suite scenario envelope-180 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (14.148272, 4.753814) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [14.148272, 4.753814]
    peak: 2.464343
    decay: 0.0177948
risk_distance: edge
vehicle:
  wheelbase_m: 1.455727
  max_lateral_accel_g: 0.571989
  speed_mps: 12.417493
  radius_m: 1.105478
  max_heading_deg: 47.2276
  curvature_model: lateral_accel
