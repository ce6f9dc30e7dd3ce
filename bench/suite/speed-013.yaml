# riskpath suite scenario speed-013 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (41.526628, -2.088579) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [41.526628, -2.088579]
    peak: 8.878474
    decay: 0.0546165
risk_distance: edge
vehicle:
  wheelbase_m: 1.018944
  max_lateral_accel_g: 0.49951
  speed_mps: 1.332211
  radius_m: 2.412488
  max_heading_deg: 57.784853
  curvature_model: lateral_accel
