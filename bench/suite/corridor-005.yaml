# riskpath suite scenario corridor-005 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (15.137508, -0.897059) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [15.137508, -0.897059]
    peak: 4.301369
    decay: 0.1378523
risk_distance: edge
vehicle:
  wheelbase_m: 1.798823
  max_lateral_accel_g: 0.403538
  speed_mps: 2.727769
  radius_m: 2.822672
  max_heading_deg: 52.857473
  curvature_model: lateral_accel
