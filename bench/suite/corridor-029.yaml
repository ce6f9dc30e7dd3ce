# riskpath suite scenario corridor-029 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (23.360182, 4.509213) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [23.360182, 4.509213]
    peak: 0.185935
    decay: 0.0621361
risk_distance: edge
vehicle:
  wheelbase_m: 2.304413
  max_lateral_accel_g: 0.635628
  speed_mps: 9.055767
  radius_m: 1.912517
  max_heading_deg: 32.609597
  curvature_model: lateral_accel
