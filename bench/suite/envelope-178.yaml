# riskpath suite scenario envelope-178 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.456706, -4.408934) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.456706, -4.408934]
    peak: 0.269103
    decay: 0.0382124
risk_distance: edge
vehicle:
  wheelbase_m: 2.291627
  max_lateral_accel_g: 0.555939
  speed_mps: 5.391158
  radius_m: 0.941533
  max_heading_deg: 29.557451
  curvature_model: lateral_accel
