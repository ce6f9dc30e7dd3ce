# riskpath suite scenario sliver-corridor-002 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.33% beyond the clearance need on the left. Path frame: risk at (40.051882, 1.897262) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [40.051882, 1.897262]
    peak: 0.280369
    decay: 0.0572141
risk_distance: edge
corridor: {left_m: 3.96223, right_m: 0.04923}
vehicle:
  wheelbase_m: 3.385619
  max_lateral_accel_g: 0.43725
  speed_mps: 5.46509
  radius_m: 2.058235
  max_heading_deg: 42.253426
  curvature_model: lateral_accel
