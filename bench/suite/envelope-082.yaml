# riskpath suite scenario envelope-082 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (44.612848, 5.187917) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [44.612848, 5.187917]
    peak: 4.205128
    decay: 0.0948248
risk_distance: edge
corridor: {left_m: 0, right_m: 11.446485}
vehicle:
  wheelbase_m: 1.049753
  max_lateral_accel_g: 0.494531
  speed_mps: 3.043224
  radius_m: 3.59999
  max_heading_deg: 58.666477
  curvature_model: paper
