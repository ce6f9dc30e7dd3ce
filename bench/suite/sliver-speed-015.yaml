# riskpath suite scenario sliver-speed-015 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.702 x the reach bound's edge 12.821 m/s. Path frame: risk at (13.398559, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [13.398559, 0]
    peak: 0.445399
    decay: 0.0057951
risk_distance: edge
vehicle:
  wheelbase_m: 3.331351
  max_lateral_accel_g: 0.433003
  speed_mps: 8.995594
  radius_m: 1.168254
  max_heading_deg: 39.599485
  curvature_model: lateral_accel
