# riskpath suite scenario corridor-009 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (15.004956, 0.26651) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [15.004956, 0.26651]
    peak: 2.289257
    decay: 0.0086205
risk_distance: edge
vehicle:
  wheelbase_m: 3.955025
  max_lateral_accel_g: 0.776102
  speed_mps: 10.459116
  radius_m: 1.618391
  max_heading_deg: 32.72298
  curvature_model: lateral_accel
