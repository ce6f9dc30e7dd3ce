# riskpath suite scenario envelope-173 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (40.39473, -6.626669) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [40.39473, -6.626669]
    peak: 1.011011
    decay: 0.3317232
risk_distance: edge
corridor: {left_m: 1.347173, right_m: 9.813907}
vehicle:
  wheelbase_m: 3.779512
  max_lateral_accel_g: 0.537977
  speed_mps: 3.249489
  radius_m: 1.339609
  max_heading_deg: 53.303148
  curvature_model: lateral_accel
