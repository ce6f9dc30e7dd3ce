# riskpath suite scenario corridor-039 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (58.976022, -0.999744) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [58.976022, -0.999744]
    peak: 0.123692
    decay: 0.0745373
risk_distance: edge
corridor: {left_m: 11.105764, right_m: 17.975945}
vehicle:
  wheelbase_m: 3.496932
  max_lateral_accel_g: 0.313217
  speed_mps: 10.288554
  radius_m: 2.615403
  max_heading_deg: 38.72369
  curvature_model: lateral_accel
