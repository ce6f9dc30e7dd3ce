# riskpath suite scenario envelope-101 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (76.412695, 3.855806) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [76.412695, 3.855806]
    peak: 1.808793
    decay: 0.4400729
risk_distance: edge
vehicle:
  wheelbase_m: 3.389594
  max_lateral_accel_g: 0.530464
  speed_mps: 14.504394
  radius_m: 3.075519
  max_heading_deg: 48.285888
  curvature_model: lateral_accel
