# riskpath suite scenario abeam-009 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (7.971838, 5.304443) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.971838, 5.304443]
    peak: 0.238319
    decay: 0.0187002
risk_distance: edge
vehicle:
  wheelbase_m: 2.642221
  max_lateral_accel_g: 0.767911
  speed_mps: 5.88328
  radius_m: 0.627522
  max_heading_deg: 28.162772
  curvature_model: lateral_accel
