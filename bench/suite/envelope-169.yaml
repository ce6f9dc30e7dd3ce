# riskpath suite scenario envelope-169 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (43.443417, 9.002118) m; the best-known value is in best_known.json.
frame: local
start: [368.053298, -39.379288]
heading_deg: -28.041221
risks:
  - position: [410.628831, -51.856973]
    peak: 4.046204
    decay: 0.2497429
risk_distance: edge
vehicle:
  wheelbase_m: 2.398645
  max_lateral_accel_g: 0.553699
  speed_mps: 10.173129
  radius_m: 0.859138
  max_heading_deg: 54.592866
  curvature_model: lateral_accel
