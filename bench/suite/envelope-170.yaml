# riskpath suite scenario envelope-170 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (70.51939, 1.340932) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [70.51939, 1.340932]
    peak: 0.664827
    decay: 0.1138519
risk_distance: edge
corridor: {left_m: 1.341773, right_m: 1.592329}
vehicle:
  wheelbase_m: 1.682139
  max_lateral_accel_g: 0.497532
  speed_mps: 2.797118
  radius_m: 1.09712
  max_heading_deg: 32.6815
  curvature_model: lateral_accel
