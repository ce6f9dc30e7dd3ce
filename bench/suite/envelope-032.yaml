# riskpath suite scenario envelope-032 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (55.593596, -0.578078) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [55.593596, -0.578078]
    peak: 5.493117
    decay: 0.0060561
risk_distance: edge
vehicle:
  wheelbase_m: 3.626168
  max_lateral_accel_g: 0.795087
  speed_mps: 5.981209
  radius_m: 1.21511
  max_heading_deg: 33.260602
  curvature_model: lateral_accel
