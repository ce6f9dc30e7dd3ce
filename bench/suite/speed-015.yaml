# riskpath suite scenario speed-015 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (23.299446, 8.814995) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [23.299446, 8.814995]
    peak: 3.378106
    decay: 0.470201
risk_distance: edge
corridor: {left_m: 27.518564, right_m: 17.078646}
vehicle:
  wheelbase_m: 2.460766
  max_lateral_accel_g: 0.656127
  speed_mps: 1.897388
  radius_m: 3.167173
  max_heading_deg: 59.073838
  curvature_model: lateral_accel
