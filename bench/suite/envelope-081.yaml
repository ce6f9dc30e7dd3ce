# riskpath suite scenario envelope-081 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (65.726791, 11.64708) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [65.726791, 11.64708]
    peak: 0.263611
    decay: 0.0281669
risk_distance: edge
vehicle:
  wheelbase_m: 1.218698
  max_lateral_accel_g: 0.560891
  speed_mps: 8.627667
  radius_m: 2.807268
  max_heading_deg: 35.564158
  curvature_model: lateral_accel
