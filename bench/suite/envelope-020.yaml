# riskpath suite scenario envelope-020 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (17.247214, -10.164464) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [17.247214, -10.164464]
    peak: 0.894611
    decay: 0.0410017
risk_distance: edge
corridor: {left_m: 0, right_m: 3.767378}
vehicle:
  wheelbase_m: 2.310296
  max_lateral_accel_g: 0.330764
  speed_mps: 12.49312
  radius_m: 1.216684
  max_heading_deg: 36.378872
  curvature_model: paper
