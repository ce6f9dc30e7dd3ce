# riskpath suite scenario envelope-057 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (62.448223, 2.828761) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [62.448223, 2.828761]
    peak: 2.618242
    decay: 0.2883391
risk_distance: edge
vehicle:
  wheelbase_m: 2.955429
  max_lateral_accel_g: 0.633377
  speed_mps: 4.313062
  radius_m: 3.441029
  max_heading_deg: 31.019637
  curvature_model: lateral_accel
