# riskpath suite scenario steer-rate-017 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 60 deg/s. Path frame: risk at (26.64103, 7.90933) m; the best-known value is in best_known.json.
frame: local
start: [13.552027, 422.504124]
heading_deg: -77.666739
risks:
  - position: [26.969282, 398.167336]
    peak: 5.142805
    decay: 0.1044002
risk_distance: edge
corridor: {left_m: 21.247198, right_m: 21.374846}
vehicle:
  wheelbase_m: 3.831216
  max_lateral_accel_g: 0.110437
  speed_mps: 14.424922
  radius_m: 0.646619
  max_heading_deg: 59.826795
  curvature_model: paper
  max_steer_rate_deg_s: 60.06973
