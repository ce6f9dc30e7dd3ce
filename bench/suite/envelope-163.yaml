# riskpath suite scenario envelope-163 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (11.139325, -1.590392) m; the best-known value is in best_known.json.
frame: local
start: [26.368049, -436.215989]
heading_deg: -166.11242
risks:
  - position: [15.17262, -437.34572]
    peak: 0.514225
    decay: 0.0872639
risk_distance: edge
corridor: {left_m: 12.964156, right_m: 0}
vehicle:
  wheelbase_m: 3.120963
  max_lateral_accel_g: 0.321127
  speed_mps: 10.265929
  radius_m: 0.526383
  max_heading_deg: 23.014259
  curvature_model: paper
