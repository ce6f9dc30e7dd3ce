# riskpath suite scenario envelope-070 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (49.992421, 10.938204) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [49.992421, 10.938204]
    peak: 2.811903
    decay: 0.0435066
risk_distance: edge
corridor: {left_m: 0.852786, right_m: 1.226228}
vehicle:
  wheelbase_m: 1.173411
  max_lateral_accel_g: 0.513781
  speed_mps: 9.719319
  radius_m: 1.027066
  max_heading_deg: 21.250873
  curvature_model: lateral_accel
