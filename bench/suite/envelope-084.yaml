# riskpath suite scenario envelope-084 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (77.339483, 6.551486) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [77.339483, 6.551486]
    peak: 3.323327
    decay: 0.0582162
risk_distance: edge
vehicle:
  wheelbase_m: 2.065464
  max_lateral_accel_g: 0.516093
  speed_mps: 11.456387
  radius_m: 1.720878
  max_heading_deg: 28.388954
  curvature_model: lateral_accel
