# riskpath suite scenario envelope-135 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (4.404336, -4.043933) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [4.404336, -4.043933]
    peak: 1.797426
    decay: 0.0172431
risk_distance: edge
vehicle:
  wheelbase_m: 3.742442
  max_lateral_accel_g: 0.327071
  speed_mps: 14.734025
  radius_m: 2.321322
  max_heading_deg: 38.564193
  curvature_model: lateral_accel
