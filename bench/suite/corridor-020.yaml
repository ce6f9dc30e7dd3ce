# riskpath suite scenario corridor-020 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (8.666798, -5.747995) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [8.666798, -5.747995]
    peak: 7.825822
    decay: 0.0342172
risk_distance: edge
corridor: {left_m: 1.650463, right_m: 1.394508}
vehicle:
  wheelbase_m: 3.413782
  max_lateral_accel_g: 0.210387
  speed_mps: 12.690642
  radius_m: 2.212092
  max_heading_deg: 24.422489
  curvature_model: lateral_accel
