# riskpath suite scenario sliver-speed-009 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.636 x the reach bound's edge 20.496 m/s. Path frame: risk at (21.364385, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [21.364385, 0]
    peak: 0.605289
    decay: 0.0416482
risk_distance: edge
vehicle:
  wheelbase_m: 3.514213
  max_lateral_accel_g: 0.753975
  speed_mps: 13.036128
  radius_m: 2.026504
  max_heading_deg: 55.577241
  curvature_model: lateral_accel
