# riskpath suite scenario corridor-013 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (42.503521, -3.420581) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [42.503521, -3.420581]
    peak: 6.791102
    decay: 0.0108751
risk_distance: edge
vehicle:
  wheelbase_m: 2.651398
  max_lateral_accel_g: 0.795621
  speed_mps: 14.485319
  radius_m: 0.629973
  max_heading_deg: 53.165524
  curvature_model: lateral_accel
