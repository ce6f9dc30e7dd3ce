# riskpath suite scenario envelope-005 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (8.688932, 4.903293) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [8.688932, 4.903293]
    peak: 0.959133
    decay: 0.0279525
risk_distance: edge
corridor: {left_m: 7.209414, right_m: 1.398573}
vehicle:
  wheelbase_m: 1.756145
  max_lateral_accel_g: 0.483787
  speed_mps: 1.136778
  radius_m: 1.533192
  max_heading_deg: 45.340481
  curvature_model: lateral_accel
