# riskpath suite scenario envelope-077 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.84811, 1.992354) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.84811, 1.992354]
    peak: 1.332981
    decay: 0.3558622
risk_distance: edge
vehicle:
  wheelbase_m: 1.475382
  max_lateral_accel_g: 0.565443
  speed_mps: 6.488619
  radius_m: 1.593748
  max_heading_deg: 24.769505
  curvature_model: paper
