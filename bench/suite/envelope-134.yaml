# riskpath suite scenario envelope-134 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (60.283338, 4.494779) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [60.283338, 4.494779]
    peak: 3.035806
    decay: 0.0364692
risk_distance: edge
vehicle:
  wheelbase_m: 1.902021
  max_lateral_accel_g: 0.5129
  speed_mps: 12.584371
  radius_m: 3.453319
  max_heading_deg: 30.204775
  curvature_model: lateral_accel
