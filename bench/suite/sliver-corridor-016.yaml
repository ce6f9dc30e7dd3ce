# riskpath suite scenario sliver-corridor-016 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.73% beyond the clearance need on the right. Path frame: risk at (18.547628, 1.988154) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [18.547628, 1.988154]
    peak: 2.731554
    decay: 0.0666627
risk_distance: edge
corridor: {left_m: 1.384268, right_m: 1.748754}
vehicle:
  wheelbase_m: 1.516075
  max_lateral_accel_g: 0.126848
  speed_mps: 1.853776
  radius_m: 3.709868
  max_heading_deg: 48.907608
  curvature_model: lateral_accel
