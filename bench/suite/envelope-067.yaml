# riskpath suite scenario envelope-067 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (78.655221, -7.085947) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [78.655221, -7.085947]
    peak: 1.203358
    decay: 0.099016
risk_distance: edge
vehicle:
  wheelbase_m: 1.000562
  max_lateral_accel_g: 0.64925
  speed_mps: 8.610539
  radius_m: 1.771067
  max_heading_deg: 45.668728
  curvature_model: lateral_accel
