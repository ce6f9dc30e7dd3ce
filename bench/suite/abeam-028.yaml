# riskpath suite scenario abeam-028 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (42.327082, -10.568524) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [42.327082, -10.568524]
    peak: 0.657583
    decay: 0.0970405
risk_distance: edge
corridor: {left_m: 14.441825, right_m: 21.373926}
vehicle:
  wheelbase_m: 2.765899
  max_lateral_accel_g: 0.366618
  speed_mps: 4.887624
  radius_m: 1.558685
  max_heading_deg: 28.974146
  curvature_model: lateral_accel
