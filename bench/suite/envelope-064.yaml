# riskpath suite scenario envelope-064 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (43.09295, 6.401987) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [43.09295, 6.401987]
    peak: 1.265552
    decay: 0.0098984
risk_distance: edge
vehicle:
  wheelbase_m: 3.055772
  max_lateral_accel_g: 0.430092
  speed_mps: 6.032055
  radius_m: 3.033231
  max_heading_deg: 35.687295
  curvature_model: lateral_accel
