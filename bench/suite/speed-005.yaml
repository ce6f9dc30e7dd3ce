# riskpath suite scenario speed-005 (category speed; scripts/make-suite --seed 20250126)
# slow vehicle (1-2 m/s). Path frame: risk at (65.963719, -9.453457) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [65.963719, -9.453457]
    peak: 0.537263
    decay: 0.2759609
risk_distance: edge
corridor: {left_m: 22.628623, right_m: 16.407772}
vehicle:
  wheelbase_m: 1.573869
  max_lateral_accel_g: 0.736678
  speed_mps: 1.77092
  radius_m: 2.568146
  max_heading_deg: 33.047493
  curvature_model: paper
