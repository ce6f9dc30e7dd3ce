# riskpath suite scenario sliver-corridor-015 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.52% beyond the clearance need on the left. Path frame: risk at (36.586052, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [36.586052, 0]
    peak: 8.474753
    decay: 0.0141244
risk_distance: edge
corridor: {left_m: 2.65496, right_m: 1.41086}
vehicle:
  wheelbase_m: 2.618723
  max_lateral_accel_g: 0.645072
  speed_mps: 2.292036
  radius_m: 2.641156
  max_heading_deg: 55.323481
  curvature_model: lateral_accel
