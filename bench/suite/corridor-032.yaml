# riskpath suite scenario corridor-032 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (27.027668, -0.052378) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [27.027668, -0.052378]
    peak: 3.259083
    decay: 0.0050615
risk_distance: edge
corridor: {left_m: 1.426433, right_m: 2.627808}
vehicle:
  wheelbase_m: 3.043472
  max_lateral_accel_g: 0.187529
  speed_mps: 6.400305
  radius_m: 1.002078
  max_heading_deg: 32.958111
  curvature_model: lateral_accel
