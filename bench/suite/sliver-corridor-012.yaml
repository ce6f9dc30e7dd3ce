# riskpath suite scenario sliver-corridor-012 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 1.00% beyond the clearance need on the right. Path frame: risk at (28.571735, -1.471238) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [28.571735, -1.471238]
    peak: 6.72608
    decay: 0.2098978
risk_distance: edge
corridor: {left_m: 0.076754, right_m: 3.207932}
vehicle:
  wheelbase_m: 1.827973
  max_lateral_accel_g: 0.197133
  speed_mps: 2.01743
  radius_m: 1.719548
  max_heading_deg: 24.276689
  curvature_model: paper
