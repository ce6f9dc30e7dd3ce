# riskpath suite scenario abeam-019 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (7.821712, 5.747588) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.821712, 5.747588]
    peak: 2.708223
    decay: 0.0911408
risk_distance: edge
vehicle:
  wheelbase_m: 1.798808
  max_lateral_accel_g: 0.652441
  speed_mps: 9.202249
  radius_m: 2.390979
  max_heading_deg: 36.316518
  curvature_model: paper
