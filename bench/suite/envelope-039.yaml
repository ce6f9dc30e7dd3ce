# riskpath suite scenario envelope-039 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (44.071866, 5.141444) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [44.071866, 5.141444]
    peak: 0.102651
    decay: 0.0504319
risk_distance: edge
vehicle:
  wheelbase_m: 3.704795
  max_lateral_accel_g: 0.667593
  speed_mps: 13.525407
  radius_m: 3.63773
  max_heading_deg: 40.023098
  curvature_model: lateral_accel
