# riskpath suite scenario envelope-106 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (40.252944, -1.814049) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [40.252944, -1.814049]
    peak: 0.139684
    decay: 0.0077228
risk_distance: edge
corridor: {left_m: 28.009902, right_m: 8.650304}
vehicle:
  wheelbase_m: 3.594739
  max_lateral_accel_g: 0.468496
  speed_mps: 14.869174
  radius_m: 0.695284
  max_heading_deg: 55.900241
  curvature_model: lateral_accel
