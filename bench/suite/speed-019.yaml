# riskpath suite scenario speed-019 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (10.357122, -2.027702) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10.357122, -2.027702]
    peak: 0.812951
    decay: 0.3645097
risk_distance: edge
corridor: {left_m: 10.371972, right_m: 13.320881}
vehicle:
  wheelbase_m: 3.355061
  max_lateral_accel_g: 0.261592
  speed_mps: 1.403054
  radius_m: 3.289075
  max_heading_deg: 29.138288
  curvature_model: lateral_accel
