# riskpath suite scenario envelope-080 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (11.942889, 6.101368) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [11.942889, 6.101368]
    peak: 0.279659
    decay: 0.0278143
risk_distance: edge
vehicle:
  wheelbase_m: 3.566554
  max_lateral_accel_g: 0.540068
  speed_mps: 1.098574
  radius_m: 3.957921
  max_heading_deg: 20.145213
  curvature_model: lateral_accel
