# riskpath suite scenario speed-016 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (54.100853, -1.874653) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [54.100853, -1.874653]
    peak: 0.182048
    decay: 0.1211632
risk_distance: edge
corridor: {left_m: 9.615414, right_m: 25.413655}
vehicle:
  wheelbase_m: 3.221954
  max_lateral_accel_g: 0.461029
  speed_mps: 14.634547
  radius_m: 1.221966
  max_heading_deg: 54.351344
  curvature_model: lateral_accel
