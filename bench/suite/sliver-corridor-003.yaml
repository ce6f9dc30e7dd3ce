# riskpath suite scenario sliver-corridor-003 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.39% beyond the clearance need on the right. Path frame: risk at (39.768941, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.768941, 0]
    peak: 0.314727
    decay: 0.2784603
risk_distance: edge
corridor: {left_m: 0, right_m: 0.989435}
vehicle:
  wheelbase_m: 3.06888
  max_lateral_accel_g: 0.593844
  speed_mps: 3.963517
  radius_m: 0.985628
  max_heading_deg: 34.494214
  curvature_model: lateral_accel
