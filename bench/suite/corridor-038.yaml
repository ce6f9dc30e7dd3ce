# riskpath suite scenario corridor-038 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (31.927362, -0.700993) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [31.927362, -0.700993]
    peak: 7.357335
    decay: 0.0277044
risk_distance: edge
corridor: {left_m: 12.011811, right_m: 0}
vehicle:
  wheelbase_m: 2.125261
  max_lateral_accel_g: 0.250142
  speed_mps: 6.889369
  radius_m: 3.018136
  max_heading_deg: 55.083873
  curvature_model: lateral_accel
