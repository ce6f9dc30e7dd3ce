# riskpath suite scenario corridor-031 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (48.277486, 5.265545) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [48.277486, 5.265545]
    peak: 0.10382
    decay: 0.0091946
risk_distance: edge
corridor: {left_m: 21.184289, right_m: 21.691469}
vehicle:
  wheelbase_m: 3.061787
  max_lateral_accel_g: 0.591626
  speed_mps: 6.645289
  radius_m: 0.960376
  max_heading_deg: 33.733313
  curvature_model: lateral_accel
