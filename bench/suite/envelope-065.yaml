# riskpath suite scenario envelope-065 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (42.250563, 8.242798) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [42.250563, 8.242798]
    peak: 1.008873
    decay: 0.0245753
risk_distance: edge
corridor: {left_m: 1.227207, right_m: 1.309585}
vehicle:
  wheelbase_m: 2.967187
  max_lateral_accel_g: 0.674822
  speed_mps: 4.927792
  radius_m: 2.593299
  max_heading_deg: 46.961771
  curvature_model: lateral_accel
