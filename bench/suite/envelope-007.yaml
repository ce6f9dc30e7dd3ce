# riskpath suite scenario envelope-007 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (27.644508, 5.781694) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [27.644508, 5.781694]
    peak: 0.28025
    decay: 0.0486418
risk_distance: edge
corridor: {left_m: 9.038, right_m: 1.451256}
vehicle:
  wheelbase_m: 1.656628
  max_lateral_accel_g: 0.547908
  speed_mps: 9.808028
  radius_m: 2.911416
  max_heading_deg: 32.00268
  curvature_model: lateral_accel
