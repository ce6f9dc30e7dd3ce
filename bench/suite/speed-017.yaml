# riskpath suite scenario speed-017 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (4.478162, 10.214667) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [4.478162, 10.214667]
    peak: 1.951655
    decay: 0.065503
risk_distance: edge
vehicle:
  wheelbase_m: 3.398094
  max_lateral_accel_g: 0.572755
  speed_mps: 1.806257
  radius_m: 1.680523
  max_heading_deg: 25.516794
  curvature_model: lateral_accel
