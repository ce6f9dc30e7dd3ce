# riskpath suite scenario sliver-corridor-005 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.93% beyond the clearance need on the left. Path frame: risk at (34.817784, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [34.817784, 0]
    peak: 5.177513
    decay: 0.0271579
risk_distance: edge
corridor: {left_m: 2.395492, right_m: 0}
vehicle:
  wheelbase_m: 2.966339
  max_lateral_accel_g: 0.270197
  speed_mps: 4.987752
  radius_m: 2.373302
  max_heading_deg: 22.884846
  curvature_model: lateral_accel
