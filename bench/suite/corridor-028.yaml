# riskpath suite scenario corridor-028 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (6.460333, -0.621062) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.460333, -0.621062]
    peak: 0.308841
    decay: 0.1214524
risk_distance: edge
corridor: {left_m: 2.044067, right_m: 1.072237}
vehicle:
  wheelbase_m: 1.908869
  max_lateral_accel_g: 0.390003
  speed_mps: 4.125057
  radius_m: 2.129774
  max_heading_deg: 50.99909
  curvature_model: paper
