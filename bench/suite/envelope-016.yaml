# riskpath suite scenario envelope-016 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (3.847542, 1.417446) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.847542, 1.417446]
    peak: 8.0693
    decay: 0.2095504
risk_distance: edge
vehicle:
  wheelbase_m: 1.659295
  max_lateral_accel_g: 0.378362
  speed_mps: 8.664724
  radius_m: 0.697489
  max_heading_deg: 27.362429
  curvature_model: lateral_accel
