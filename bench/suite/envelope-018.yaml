# riskpath suite scenario envelope-018 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (19.732035, 2.327569) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [19.732035, 2.327569]
    peak: 4.322734
    decay: 0.0388623
risk_distance: edge
corridor: {left_m: 0.978681, right_m: 1.814778}
vehicle:
  wheelbase_m: 3.26403
  max_lateral_accel_g: 0.731643
  speed_mps: 3.373611
  radius_m: 0.548121
  max_heading_deg: 58.104394
  curvature_model: lateral_accel
