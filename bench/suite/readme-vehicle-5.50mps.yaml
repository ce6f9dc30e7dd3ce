# riskpath suite scenario readme-vehicle-5.50mps (category readme-vehicle; scripts/make-suite --seed 20250126)
# the README vehicle (L 3 m, 0.4 g, lateral_accel, R_V 2.7 m, risk [10, 0]) at 5.50 m/s. Path frame: risk at (10, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10, 0]
    peak: 1
    decay: 0.02
risk_distance: edge
vehicle:
  wheelbase_m: 3
  max_lateral_accel_g: 0.4
  speed_mps: 5.5
  radius_m: 2.7
  max_heading_deg: 45
  curvature_model: lateral_accel
