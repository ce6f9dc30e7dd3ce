# riskpath suite scenario envelope-092 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (4.728022, -11.824354) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [4.728022, -11.824354]
    peak: 0.994406
    decay: 0.0365113
risk_distance: edge
corridor: {left_m: 8.012224, right_m: 0}
vehicle:
  wheelbase_m: 1.036298
  max_lateral_accel_g: 0.691538
  speed_mps: 2.500114
  radius_m: 3.849786
  max_heading_deg: 48.600409
  curvature_model: lateral_accel
