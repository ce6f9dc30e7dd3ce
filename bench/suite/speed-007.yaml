# riskpath suite scenario speed-007 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (43.84783, -5.306373) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [43.84783, -5.306373]
    peak: 0.299098
    decay: 0.2965593
risk_distance: edge
vehicle:
  wheelbase_m: 2.628419
  max_lateral_accel_g: 0.219479
  speed_mps: 1.881198
  radius_m: 2.898358
  max_heading_deg: 54.101879
  curvature_model: paper
