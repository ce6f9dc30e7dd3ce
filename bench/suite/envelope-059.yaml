# riskpath suite scenario envelope-059 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (60.004564, 1.868122) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [60.004564, 1.868122]
    peak: 0.474447
    decay: 0.1011234
risk_distance: edge
vehicle:
  wheelbase_m: 2.230915
  max_lateral_accel_g: 0.610612
  speed_mps: 14.666301
  radius_m: 1.764841
  max_heading_deg: 42.177282
  curvature_model: paper
