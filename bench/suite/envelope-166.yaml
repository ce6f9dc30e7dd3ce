# riskpath suite scenario envelope-166 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (70.257, -6.941918) m; the best-known value is in best_known.json.
frame: local
start: [-184.991064, 155.398809]
heading_deg: 127.567577
risks:
  - position: [-222.324121, 215.319416]
    peak: 0.907802
    decay: 0.4346861
risk_distance: edge
vehicle:
  wheelbase_m: 1.327189
  max_lateral_accel_g: 0.421165
  speed_mps: 2.543397
  radius_m: 1.528151
  max_heading_deg: 40.916525
  curvature_model: lateral_accel
