# riskpath suite scenario envelope-107 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (9.873178, -6.435976) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.873178, -6.435976]
    peak: 1.781218
    decay: 0.3695472
risk_distance: edge
corridor: {left_m: 10.410521, right_m: 10.893382}
vehicle:
  wheelbase_m: 3.40082
  max_lateral_accel_g: 0.538374
  speed_mps: 5.638255
  radius_m: 0.821623
  max_heading_deg: 34.422863
  curvature_model: lateral_accel
