# riskpath suite scenario abeam-027 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (8.105828, 4.397023) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [8.105828, 4.397023]
    peak: 4.269781
    decay: 0.1875517
risk_distance: edge
vehicle:
  wheelbase_m: 1.673525
  max_lateral_accel_g: 0.729744
  speed_mps: 3.276146
  radius_m: 1.997453
  max_heading_deg: 21.597419
  curvature_model: lateral_accel
