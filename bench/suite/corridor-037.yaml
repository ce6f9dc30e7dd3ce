# riskpath suite scenario corridor-037 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (47.494699, -2.143373) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [47.494699, -2.143373]
    peak: 0.14144
    decay: 0.2176288
risk_distance: edge
vehicle:
  wheelbase_m: 2.152884
  max_lateral_accel_g: 0.133314
  speed_mps: 5.486203
  radius_m: 2.890387
  max_heading_deg: 24.776015
  curvature_model: lateral_accel
