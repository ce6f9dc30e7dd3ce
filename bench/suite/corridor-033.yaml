# riskpath suite scenario corridor-033 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (48.333112, -2.756382) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [48.333112, -2.756382]
    peak: 0.164036
    decay: 0.0163772
risk_distance: edge
vehicle:
  wheelbase_m: 3.850029
  max_lateral_accel_g: 0.627985
  speed_mps: 14.909174
  radius_m: 2.782768
  max_heading_deg: 24.053227
  curvature_model: lateral_accel
