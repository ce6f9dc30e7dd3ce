# riskpath suite scenario speed-003 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (61.838962, -3.455362) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [61.838962, -3.455362]
    peak: 2.910523
    decay: 0.237215
risk_distance: edge
vehicle:
  wheelbase_m: 1.120664
  max_lateral_accel_g: 0.601325
  speed_mps: 1.85749
  radius_m: 2.714887
  max_heading_deg: 46.728033
  curvature_model: lateral_accel
