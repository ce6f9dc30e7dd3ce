# riskpath suite scenario envelope-046 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (75.554285, -10.054083) m; the best-known value is in best_known.json.
frame: local
start: [82.193676, 458.962608]
heading_deg: -146.768032
risks:
  - position: [13.485699, 425.966418]
    peak: 0.451888
    decay: 0.1870783
risk_distance: center
corridor: {left_m: 27.999404, right_m: 12.978732}
vehicle:
  wheelbase_m: 1.546642
  max_lateral_accel_g: 0.49554
  speed_mps: 2.701326
  radius_m: 3.723731
  max_heading_deg: 48.851885
  curvature_model: lateral_accel
