# riskpath suite scenario sliver-corridor-011 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 1.58% beyond the clearance need on the left. Path frame: risk at (56.621743, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [56.621743, 0]
    peak: 0.1565
    decay: 0.011251
risk_distance: edge
corridor: {left_m: 2.413694, right_m: 0.310899}
vehicle:
  wheelbase_m: 3.52775
  max_lateral_accel_g: 0.300875
  speed_mps: 3.92346
  radius_m: 2.376186
  max_heading_deg: 52.135971
  curvature_model: lateral_accel
