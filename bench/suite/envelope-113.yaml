# riskpath suite scenario envelope-113 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (37.249742, -7.323834) m; the best-known value is in best_known.json.
frame: local
start: [483.491034, -221.247611]
heading_deg: 3.539107
risks:
  - position: [521.121836, -226.258058]
    peak: 4.723508
    decay: 0.1017734
risk_distance: edge
vehicle:
  wheelbase_m: 3.169904
  max_lateral_accel_g: 0.165657
  speed_mps: 8.323096
  radius_m: 2.097537
  max_heading_deg: 34.314946
  curvature_model: paper
