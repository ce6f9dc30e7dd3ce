# riskpath suite scenario abeam-006 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (51.419418, 7.604953) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [51.419418, 7.604953]
    peak: 0.286772
    decay: 0.1757818
risk_distance: edge
corridor: {left_m: 27.825968, right_m: 20.517522}
vehicle:
  wheelbase_m: 2.112214
  max_lateral_accel_g: 0.762664
  speed_mps: 5.708532
  radius_m: 0.839228
  max_heading_deg: 37.366402
  curvature_model: lateral_accel
