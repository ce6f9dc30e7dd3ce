# riskpath suite scenario envelope-146 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (45.57662, 3.24506) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [45.57662, 3.24506]
    peak: 2.155294
    decay: 0.1056368
risk_distance: edge
vehicle:
  wheelbase_m: 1.404965
  max_lateral_accel_g: 0.578434
  speed_mps: 7.472497
  radius_m: 2.657176
  max_heading_deg: 23.366063
  curvature_model: lateral_accel
