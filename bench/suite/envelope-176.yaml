# riskpath suite scenario envelope-176 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (19.583552, -10.597864) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [19.583552, -10.597864]
    peak: 3.414265
    decay: 0.0103879
risk_distance: edge
corridor: {left_m: 0, right_m: 11.012803}
vehicle:
  wheelbase_m: 1.847136
  max_lateral_accel_g: 0.797325
  speed_mps: 7.193011
  radius_m: 2.806972
  max_heading_deg: 42.852947
  curvature_model: paper
