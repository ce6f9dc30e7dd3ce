# riskpath suite scenario envelope-159 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (34.161621, -7.431504) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [34.161621, -7.431504]
    peak: 0.509272
    decay: 0.0560371
risk_distance: edge
vehicle:
  wheelbase_m: 1.965089
  max_lateral_accel_g: 0.532638
  speed_mps: 10.591398
  radius_m: 2.867327
  max_heading_deg: 41.648352
  curvature_model: lateral_accel
