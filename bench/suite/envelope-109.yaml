# riskpath suite scenario envelope-109 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (21.34393, -8.837972) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [21.34393, -8.837972]
    peak: 0.450645
    decay: 0.013674
risk_distance: edge
corridor: {left_m: 1.162356, right_m: 11.821496}
vehicle:
  wheelbase_m: 2.532759
  max_lateral_accel_g: 0.142862
  speed_mps: 13.701405
  radius_m: 1.834759
  max_heading_deg: 54.584939
  curvature_model: paper
