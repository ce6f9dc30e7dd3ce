# riskpath suite scenario envelope-008 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (38.224767, -1.562697) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [38.224767, -1.562697]
    peak: 0.91276
    decay: 0.0215639
risk_distance: edge
corridor: {left_m: 7.803451, right_m: 0}
vehicle:
  wheelbase_m: 2.013816
  max_lateral_accel_g: 0.18872
  speed_mps: 2.642827
  radius_m: 3.958945
  max_heading_deg: 33.6673
  curvature_model: lateral_accel
