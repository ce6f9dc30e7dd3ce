# riskpath suite scenario envelope-001 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (60.76843, -2.87489) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [60.76843, -2.87489]
    peak: 0.800484
    decay: 0.0113137
risk_distance: edge
vehicle:
  wheelbase_m: 3.43871
  max_lateral_accel_g: 0.719999
  speed_mps: 14.465176
  radius_m: 0.979269
  max_heading_deg: 20.865291
  curvature_model: lateral_accel
