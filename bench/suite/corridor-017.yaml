# riskpath suite scenario corridor-017 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (9.47889, -3.921996) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.47889, -3.921996]
    peak: 0.250458
    decay: 0.3538917
risk_distance: edge
vehicle:
  wheelbase_m: 1.60573
  max_lateral_accel_g: 0.259587
  speed_mps: 8.514786
  radius_m: 1.10419
  max_heading_deg: 44.320942
  curvature_model: lateral_accel
