# riskpath suite scenario envelope-021 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (17.746519, -6.109759) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [17.746519, -6.109759]
    peak: 0.144604
    decay: 0.184134
risk_distance: center
corridor: {left_m: 8.51962, right_m: 0}
vehicle:
  wheelbase_m: 3.051264
  max_lateral_accel_g: 0.366439
  speed_mps: 12.929793
  radius_m: 0.582622
  max_heading_deg: 51.7196
  curvature_model: lateral_accel
