# riskpath suite scenario envelope-132 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (3.614592, -7.992411) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.614592, -7.992411]
    peak: 0.158503
    decay: 0.3163466
risk_distance: center
vehicle:
  wheelbase_m: 1.215382
  max_lateral_accel_g: 0.742297
  speed_mps: 1.602615
  radius_m: 0.758201
  max_heading_deg: 41.205145
  curvature_model: lateral_accel
