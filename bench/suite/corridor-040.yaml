# riskpath suite scenario corridor-040 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (40.023667, -3.343929) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [40.023667, -3.343929]
    peak: 2.109854
    decay: 0.1285857
risk_distance: edge
corridor: {left_m: 0.684193, right_m: 5.663803}
vehicle:
  wheelbase_m: 2.990026
  max_lateral_accel_g: 0.69918
  speed_mps: 13.673619
  radius_m: 1.502922
  max_heading_deg: 45.507815
  curvature_model: paper
