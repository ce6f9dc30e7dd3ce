# riskpath suite scenario sliver-corridor-013 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.53% beyond the clearance need on the left. Path frame: risk at (14.590981, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [14.590981, 0]
    peak: 2.780106
    decay: 0.1261101
risk_distance: edge
corridor: {left_m: 0.802103, right_m: 0}
vehicle:
  wheelbase_m: 3.241132
  max_lateral_accel_g: 0.543139
  speed_mps: 2.698233
  radius_m: 0.797894
  max_heading_deg: 50.248231
  curvature_model: paper
