# riskpath suite scenario envelope-042 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.630907, -4.714839) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.630907, -4.714839]
    peak: 0.819258
    decay: 0.0114717
risk_distance: edge
corridor: {left_m: 3.015309, right_m: 0}
vehicle:
  wheelbase_m: 1.538183
  max_lateral_accel_g: 0.643287
  speed_mps: 11.751118
  radius_m: 0.784945
  max_heading_deg: 27.651802
  curvature_model: paper
