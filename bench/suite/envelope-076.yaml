# riskpath suite scenario envelope-076 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (68.731047, -8.129209) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [68.731047, -8.129209]
    peak: 2.113737
    decay: 0.0332506
risk_distance: center
vehicle:
  wheelbase_m: 3.525868
  max_lateral_accel_g: 0.376221
  speed_mps: 3.589471
  radius_m: 1.793379
  max_heading_deg: 39.537935
  curvature_model: lateral_accel
