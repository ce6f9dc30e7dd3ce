# riskpath suite scenario envelope-086 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (42.838843, -10.957071) m; the best-known value is in best_known.json.
frame: local
start: [237.957957, 275.315863]
heading_deg: -118.476501
risks:
  - position: [207.901065, 242.884287]
    peak: 0.915221
    decay: 0.0090126
risk_distance: center
vehicle:
  wheelbase_m: 1.823173
  max_lateral_accel_g: 0.42634
  speed_mps: 7.123785
  radius_m: 3.951941
  max_heading_deg: 48.86498
  curvature_model: paper
