# riskpath suite scenario corridor-023 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (9.678886, 2.159578) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.678886, 2.159578]
    peak: 0.374787
    decay: 0.1125125
risk_distance: edge
corridor: {left_m: 19.092076, right_m: 21.835152}
vehicle:
  wheelbase_m: 3.304885
  max_lateral_accel_g: 0.243832
  speed_mps: 2.825662
  radius_m: 1.378093
  max_heading_deg: 51.597688
  curvature_model: paper
