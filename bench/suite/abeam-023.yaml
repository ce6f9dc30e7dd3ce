# riskpath suite scenario abeam-023 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (7.676789, -5.149181) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.676789, -5.149181]
    peak: 0.199955
    decay: 0.0546249
risk_distance: edge
vehicle:
  wheelbase_m: 3.695892
  max_lateral_accel_g: 0.328653
  speed_mps: 2.069367
  radius_m: 2.267283
  max_heading_deg: 35.341057
  curvature_model: lateral_accel
