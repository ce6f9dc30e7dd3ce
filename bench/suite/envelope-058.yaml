# riskpath suite scenario envelope-058 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (24.919813, 5.568609) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [24.919813, 5.568609]
    peak: 5.955938
    decay: 0.0133736
risk_distance: edge
vehicle:
  wheelbase_m: 3.421151
  max_lateral_accel_g: 0.112725
  speed_mps: 10.109465
  radius_m: 0.668295
  max_heading_deg: 37.43367
  curvature_model: lateral_accel
