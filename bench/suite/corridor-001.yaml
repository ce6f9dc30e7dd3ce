# riskpath suite scenario corridor-001 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (23.410844, 4.884331) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [23.410844, 4.884331]
    peak: 8.191705
    decay: 0.3977064
risk_distance: edge
vehicle:
  wheelbase_m: 3.686723
  max_lateral_accel_g: 0.331615
  speed_mps: 14.168923
  radius_m: 3.433729
  max_heading_deg: 55.674267
  curvature_model: paper
