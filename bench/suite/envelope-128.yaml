# riskpath suite scenario envelope-128 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (55.759811, 7.3096) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [55.759811, 7.3096]
    peak: 0.944366
    decay: 0.1519526
risk_distance: edge
vehicle:
  wheelbase_m: 2.736835
  max_lateral_accel_g: 0.291289
  speed_mps: 1.233841
  radius_m: 3.839094
  max_heading_deg: 26.119581
  curvature_model: lateral_accel
