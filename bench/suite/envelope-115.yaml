# riskpath suite scenario envelope-115 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (75.198475, -11.314762) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [75.198475, -11.314762]
    peak: 0.411931
    decay: 0.0199161
risk_distance: edge
corridor: {left_m: 14.815402, right_m: 0}
vehicle:
  wheelbase_m: 1.519785
  max_lateral_accel_g: 0.348995
  speed_mps: 11.893204
  radius_m: 2.311346
  max_heading_deg: 40.983109
  curvature_model: lateral_accel
