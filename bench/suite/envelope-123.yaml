# riskpath suite scenario envelope-123 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (42.251435, 6.602689) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [42.251435, 6.602689]
    peak: 0.408471
    decay: 0.0188067
risk_distance: edge
vehicle:
  wheelbase_m: 1.187026
  max_lateral_accel_g: 0.123513
  speed_mps: 3.109452
  radius_m: 3.231587
  max_heading_deg: 23.661977
  curvature_model: paper
