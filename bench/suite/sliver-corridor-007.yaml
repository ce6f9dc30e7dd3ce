# riskpath suite scenario sliver-corridor-007 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 2.67% beyond the clearance need on the right. Path frame: risk at (30.971634, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [30.971634, 0]
    peak: 0.209916
    decay: 0.0272624
risk_distance: edge
corridor: {left_m: 1.129772, right_m: 1.598746}
vehicle:
  wheelbase_m: 3.915056
  max_lateral_accel_g: 0.213898
  speed_mps: 1.585234
  radius_m: 1.557169
  max_heading_deg: 41.291789
  curvature_model: paper
