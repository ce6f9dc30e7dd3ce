# riskpath suite scenario corridor-024 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (10.202414, -4.403177) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10.202414, -4.403177]
    peak: 0.386606
    decay: 0.0475443
risk_distance: edge
corridor: {left_m: 1.109568, right_m: 0.837934}
vehicle:
  wheelbase_m: 1.209564
  max_lateral_accel_g: 0.649229
  speed_mps: 1.952652
  radius_m: 1.935255
  max_heading_deg: 36.363209
  curvature_model: lateral_accel
