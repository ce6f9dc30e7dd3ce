# riskpath suite scenario sliver-corridor-001 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.36% beyond the clearance need on the right. Path frame: risk at (29.258866, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [29.258866, 0]
    peak: 2.302322
    decay: 0.2212362
risk_distance: center
corridor: {left_m: 0, right_m: 2.339041}
vehicle:
  wheelbase_m: 3.40033
  max_lateral_accel_g: 0.153956
  speed_mps: 1.637712
  radius_m: 2.330627
  max_heading_deg: 29.742609
  curvature_model: lateral_accel
