# riskpath suite scenario envelope-027 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (22.852752, 11.080565) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [22.852752, 11.080565]
    peak: 6.495211
    decay: 0.3923125
risk_distance: edge
corridor: {left_m: 29.344996, right_m: 24.211715}
vehicle:
  wheelbase_m: 2.632364
  max_lateral_accel_g: 0.575078
  speed_mps: 1.891274
  radius_m: 2.680689
  max_heading_deg: 55.390166
  curvature_model: paper
