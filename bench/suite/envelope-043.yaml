# riskpath suite scenario envelope-043 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (44.606363, -5.194877) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [44.606363, -5.194877]
    peak: 5.374308
    decay: 0.0056272
risk_distance: edge
vehicle:
  wheelbase_m: 1.569378
  max_lateral_accel_g: 0.676951
  speed_mps: 10.601103
  radius_m: 2.330942
  max_heading_deg: 21.895709
  curvature_model: lateral_accel
