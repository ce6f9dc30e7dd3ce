# riskpath suite scenario sliver-corridor-008 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.83% beyond the clearance need on the right. Path frame: risk at (17.245218, -1.421338) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [17.245218, -1.421338]
    peak: 6.984235
    decay: 0.1185454
risk_distance: edge
corridor: {left_m: 0, right_m: 3.921807}
vehicle:
  wheelbase_m: 1.035715
  max_lateral_accel_g: 0.318834
  speed_mps: 4.735049
  radius_m: 2.479969
  max_heading_deg: 46.584304
  curvature_model: paper
