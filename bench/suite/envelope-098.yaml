# riskpath suite scenario envelope-098 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (79.723294, 8.892901) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [79.723294, 8.892901]
    peak: 0.222074
    decay: 0.0569906
risk_distance: edge
corridor: {left_m: 26.963844, right_m: 11.05079}
vehicle:
  wheelbase_m: 3.865479
  max_lateral_accel_g: 0.269951
  speed_mps: 2.923484
  radius_m: 3.688812
  max_heading_deg: 31.467754
  curvature_model: lateral_accel
