# riskpath suite scenario envelope-071 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (35.686091, 11.238556) m; the best-known value is in best_known.json.
frame: local
start: [-204.863749, -17.090187]
heading_deg: 13.599964
risks:
  - position: [-172.820906, 2.224534]
    peak: 6.754966
    decay: 0.0051198
risk_distance: edge
corridor: {left_m: 15.83728, right_m: 0.222552}
vehicle:
  wheelbase_m: 3.783504
  max_lateral_accel_g: 0.705336
  speed_mps: 1.190787
  radius_m: 3.666353
  max_heading_deg: 32.568045
  curvature_model: paper
