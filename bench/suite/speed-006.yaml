# riskpath suite scenario speed-006 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (59.71545, -4.55761) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [59.71545, -4.55761]
    peak: 3.016915
    decay: 0.008997
risk_distance: edge
corridor: {left_m: 22.812536, right_m: 22.008698}
vehicle:
  wheelbase_m: 2.72245
  max_lateral_accel_g: 0.506378
  speed_mps: 13.828003
  radius_m: 3.374264
  max_heading_deg: 47.89524
  curvature_model: lateral_accel
