# riskpath suite scenario envelope-051 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (42.489397, -8.426762) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [42.489397, -8.426762]
    peak: 8.963377
    decay: 0.0456735
risk_distance: edge
vehicle:
  wheelbase_m: 3.137434
  max_lateral_accel_g: 0.604346
  speed_mps: 7.14352
  radius_m: 0.88685
  max_heading_deg: 49.222099
  curvature_model: paper
