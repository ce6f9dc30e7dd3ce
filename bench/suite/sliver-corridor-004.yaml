# riskpath suite scenario sliver-corridor-004 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 1.60% beyond the clearance need on the left. Path frame: risk at (13.105306, -1.758878) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [13.105306, -1.758878]
    peak: 1.280656
    decay: 0.0804889
risk_distance: edge
corridor: {left_m: 1.459465, right_m: 0}
vehicle:
  wheelbase_m: 3.523846
  max_lateral_accel_g: 0.117161
  speed_mps: 2.331647
  radius_m: 3.167716
  max_heading_deg: 57.807742
  curvature_model: paper
