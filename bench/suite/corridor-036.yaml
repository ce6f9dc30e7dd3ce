# riskpath suite scenario corridor-036 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (43.652475, -2.491397) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [43.652475, -2.491397]
    peak: 5.957326
    decay: 0.0059093
risk_distance: center
corridor: {left_m: 0.103918, right_m: 6.101358}
vehicle:
  wheelbase_m: 3.576973
  max_lateral_accel_g: 0.496938
  speed_mps: 10.45319
  radius_m: 2.618219
  max_heading_deg: 47.867838
  curvature_model: lateral_accel
