# riskpath suite scenario envelope-149 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (27.374406, 7.492146) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [27.374406, 7.492146]
    peak: 1.32193
    decay: 0.1004469
risk_distance: edge
vehicle:
  wheelbase_m: 1.920401
  max_lateral_accel_g: 0.717534
  speed_mps: 5.668375
  radius_m: 2.000949
  max_heading_deg: 56.482884
  curvature_model: lateral_accel
