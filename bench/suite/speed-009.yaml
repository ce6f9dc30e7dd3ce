# riskpath suite scenario speed-009 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (17.136747, 0.56071) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [17.136747, 0.56071]
    peak: 3.762269
    decay: 0.0458412
risk_distance: edge
vehicle:
  wheelbase_m: 3.488128
  max_lateral_accel_g: 0.139926
  speed_mps: 1.948999
  radius_m: 2.641684
  max_heading_deg: 32.294504
  curvature_model: paper
