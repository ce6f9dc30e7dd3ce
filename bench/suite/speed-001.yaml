# riskpath suite scenario speed-001 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (20.774665, -0.797031) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [20.774665, -0.797031]
    peak: 7.165371
    decay: 0.077882
risk_distance: edge
corridor: {left_m: 14.606126, right_m: 17.153231}
vehicle:
  wheelbase_m: 2.200859
  max_lateral_accel_g: 0.793626
  speed_mps: 1.80411
  radius_m: 3.340403
  max_heading_deg: 53.121998
  curvature_model: lateral_accel
