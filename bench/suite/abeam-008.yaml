# riskpath suite scenario abeam-008 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (25.964319, 6.095994) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [25.964319, 6.095994]
    peak: 1.053093
    decay: 0.0321428
risk_distance: edge
vehicle:
  wheelbase_m: 3.142295
  max_lateral_accel_g: 0.462745
  speed_mps: 8.366474
  radius_m: 2.850084
  max_heading_deg: 47.892003
  curvature_model: paper
