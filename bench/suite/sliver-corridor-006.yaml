# riskpath suite scenario sliver-corridor-006 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 1.80% beyond the clearance need on the right. Path frame: risk at (39.700501, 1.337794) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.700501, 1.337794]
    peak: 0.333518
    decay: 0.0059665
risk_distance: edge
corridor: {left_m: 0, right_m: 0.316349}
vehicle:
  wheelbase_m: 1.849491
  max_lateral_accel_g: 0.436904
  speed_mps: 4.579899
  radius_m: 1.624821
  max_heading_deg: 44.850227
  curvature_model: lateral_accel
