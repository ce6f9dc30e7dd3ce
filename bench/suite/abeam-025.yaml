# riskpath suite scenario abeam-025 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (6.482968, -7.4995) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.482968, -7.4995]
    peak: 3.481364
    decay: 0.007431
risk_distance: edge
vehicle:
  wheelbase_m: 3.52628
  max_lateral_accel_g: 0.685387
  speed_mps: 9.378597
  radius_m: 2.793095
  max_heading_deg: 27.014947
  curvature_model: paper
