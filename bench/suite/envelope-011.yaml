# riskpath suite scenario envelope-011 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (76.468256, 0.852583) m; the best-known value is in best_known.json.
frame: local
start: [-209.92944, 472.038523]
heading_deg: -55.177894
risks:
  - position: [-165.563835, 409.750368]
    peak: 0.46908
    decay: 0.1311423
risk_distance: edge
vehicle:
  wheelbase_m: 1.231078
  max_lateral_accel_g: 0.404728
  speed_mps: 7.284694
  radius_m: 3.430371
  max_heading_deg: 26.60667
  curvature_model: lateral_accel
