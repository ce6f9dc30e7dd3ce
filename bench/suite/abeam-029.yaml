# riskpath suite scenario abeam-029 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (5.551926, -7.254423) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.551926, -7.254423]
    peak: 3.492901
    decay: 0.436154
risk_distance: edge
corridor: {left_m: 25.617349, right_m: 10.780475}
vehicle:
  wheelbase_m: 1.843946
  max_lateral_accel_g: 0.378789
  speed_mps: 9.825878
  radius_m: 2.683981
  max_heading_deg: 32.921981
  curvature_model: lateral_accel
