# riskpath suite scenario abeam-001 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (3.803495, -5.067348) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.803495, -5.067348]
    peak: 0.848289
    decay: 0.0219898
risk_distance: edge
corridor: {left_m: 26.401519, right_m: 11.217995}
vehicle:
  wheelbase_m: 1.664354
  max_lateral_accel_g: 0.384068
  speed_mps: 9.844828
  radius_m: 2.424057
  max_heading_deg: 24.83891
  curvature_model: lateral_accel
