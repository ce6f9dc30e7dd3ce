# riskpath suite scenario envelope-072 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (45.041167, 6.215335) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [45.041167, 6.215335]
    peak: 0.728598
    decay: 0.0702719
risk_distance: edge
corridor: {left_m: 8.527966, right_m: 0.862021}
vehicle:
  wheelbase_m: 2.627019
  max_lateral_accel_g: 0.588157
  speed_mps: 12.325418
  radius_m: 1.928868
  max_heading_deg: 30.838535
  curvature_model: lateral_accel
