# riskpath suite scenario abeam-021 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (3.915899, -7.724146) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.915899, -7.724146]
    peak: 0.831145
    decay: 0.0242277
risk_distance: edge
corridor: {left_m: 16.495027, right_m: 14.015779}
vehicle:
  wheelbase_m: 3.934293
  max_lateral_accel_g: 0.187512
  speed_mps: 7.153456
  radius_m: 3.444112
  max_heading_deg: 22.741546
  curvature_model: paper
