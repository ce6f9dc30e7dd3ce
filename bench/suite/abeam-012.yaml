# riskpath suite scenario abeam-012 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (18.940675, 9.018902) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [18.940675, 9.018902]
    peak: 0.603942
    decay: 0.0101672
risk_distance: edge
vehicle:
  wheelbase_m: 3.303175
  max_lateral_accel_g: 0.728162
  speed_mps: 1.837954
  radius_m: 2.286821
  max_heading_deg: 47.909396
  curvature_model: paper
