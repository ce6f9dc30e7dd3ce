# riskpath suite scenario envelope-013 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (20.793892, -10.807473) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [20.793892, -10.807473]
    peak: 0.305191
    decay: 0.0139961
risk_distance: center
corridor: {left_m: 0.809785, right_m: 14.132208}
vehicle:
  wheelbase_m: 2.420812
  max_lateral_accel_g: 0.56602
  speed_mps: 10.894483
  radius_m: 2.871162
  max_heading_deg: 28.586783
  curvature_model: lateral_accel
