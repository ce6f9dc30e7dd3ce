# riskpath suite scenario envelope-168 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (29.159222, -7.140161) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [29.159222, -7.140161]
    peak: 0.483679
    decay: 0.1843594
risk_distance: edge
vehicle:
  wheelbase_m: 1.059267
  max_lateral_accel_g: 0.153323
  speed_mps: 13.134741
  radius_m: 1.992435
  max_heading_deg: 44.291919
  curvature_model: lateral_accel
