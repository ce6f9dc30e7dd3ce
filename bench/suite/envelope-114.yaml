# riskpath suite scenario envelope-114 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (43.131409, -7.311048) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [43.131409, -7.311048]
    peak: 0.861727
    decay: 0.0595221
risk_distance: edge
corridor: {left_m: 0.384182, right_m: 0.707003}
vehicle:
  wheelbase_m: 3.955113
  max_lateral_accel_g: 0.729014
  speed_mps: 8.08583
  radius_m: 0.815036
  max_heading_deg: 37.745053
  curvature_model: lateral_accel
