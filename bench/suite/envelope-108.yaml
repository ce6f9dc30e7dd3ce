# riskpath suite scenario envelope-108 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (59.496604, 3.378924) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [59.496604, 3.378924]
    peak: 0.882853
    decay: 0.0112735
risk_distance: edge
corridor: {left_m: 21.390521, right_m: 11.276054}
vehicle:
  wheelbase_m: 3.651795
  max_lateral_accel_g: 0.658176
  speed_mps: 6.473323
  radius_m: 1.205765
  max_heading_deg: 52.602536
  curvature_model: paper
