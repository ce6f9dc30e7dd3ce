# riskpath suite scenario corridor-021 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (36.31308, -3.773526) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [36.31308, -3.773526]
    peak: 1.615224
    decay: 0.0056628
risk_distance: edge
vehicle:
  wheelbase_m: 1.493626
  max_lateral_accel_g: 0.411649
  speed_mps: 4.558357
  radius_m: 2.373653
  max_heading_deg: 39.132273
  curvature_model: lateral_accel
