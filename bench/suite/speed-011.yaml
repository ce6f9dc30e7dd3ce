# riskpath suite scenario speed-011 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (28.395807, -8.297966) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [28.395807, -8.297966]
    peak: 4.264419
    decay: 0.0075357
risk_distance: edge
corridor: {left_m: 24.555135, right_m: 13.042378}
vehicle:
  wheelbase_m: 1.900227
  max_lateral_accel_g: 0.341749
  speed_mps: 1.843196
  radius_m: 1.634303
  max_heading_deg: 29.659199
  curvature_model: lateral_accel
