# riskpath suite scenario envelope-090 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (48.328772, -7.55769) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [48.328772, -7.55769]
    peak: 0.179367
    decay: 0.0952447
risk_distance: edge
vehicle:
  wheelbase_m: 1.818935
  max_lateral_accel_g: 0.265546
  speed_mps: 7.437173
  radius_m: 3.916985
  max_heading_deg: 34.460978
  curvature_model: lateral_accel
