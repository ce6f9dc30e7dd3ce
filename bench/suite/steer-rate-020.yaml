# riskpath suite scenario steer-rate-020 (category steer-rate; scripts/make-suite --seed 20250126)
# steering-rate limit 66 deg/s. Path frame: risk at (53.940201, 1.724224) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [53.940201, 1.724224]
    peak: 2.170843
    decay: 0.3140839
risk_distance: edge
vehicle:
  wheelbase_m: 1.044415
  max_lateral_accel_g: 0.678634
  speed_mps: 1.645886
  radius_m: 1.31696
  max_heading_deg: 32.565798
  curvature_model: paper
  max_steer_rate_deg_s: 66.032923
