# riskpath suite scenario abeam-024 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (46.226698, -8.315733) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [46.226698, -8.315733]
    peak: 1.971987
    decay: 0.0812978
risk_distance: edge
corridor: {left_m: 14.470344, right_m: 15.70619}
vehicle:
  wheelbase_m: 3.466007
  max_lateral_accel_g: 0.42945
  speed_mps: 4.773942
  radius_m: 1.78871
  max_heading_deg: 52.49972
  curvature_model: lateral_accel
