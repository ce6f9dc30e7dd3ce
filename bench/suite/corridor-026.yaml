# riskpath suite scenario corridor-026 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (7.679059, -4.795492) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.679059, -4.795492]
    peak: 0.396324
    decay: 0.3482596
risk_distance: edge
corridor: {left_m: 0, right_m: 14.795963}
vehicle:
  wheelbase_m: 2.217166
  max_lateral_accel_g: 0.734684
  speed_mps: 7.066003
  radius_m: 3.863178
  max_heading_deg: 43.991322
  curvature_model: paper
