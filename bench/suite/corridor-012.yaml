# riskpath suite scenario corridor-012 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (39.926135, -1.59593) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.926135, -1.59593]
    peak: 4.624701
    decay: 0.0242004
risk_distance: edge
corridor: {left_m: 0.914183, right_m: 5.422113}
vehicle:
  wheelbase_m: 1.646139
  max_lateral_accel_g: 0.545693
  speed_mps: 4.832879
  radius_m: 2.208052
  max_heading_deg: 39.925186
  curvature_model: lateral_accel
