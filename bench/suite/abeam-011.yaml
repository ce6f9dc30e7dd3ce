# riskpath suite scenario abeam-011 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (8.627533, -7.304137) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [8.627533, -7.304137]
    peak: 0.340102
    decay: 0.0594833
risk_distance: edge
vehicle:
  wheelbase_m: 3.458682
  max_lateral_accel_g: 0.392042
  speed_mps: 10.02489
  radius_m: 2.136241
  max_heading_deg: 24.035943
  curvature_model: lateral_accel
