# riskpath suite scenario envelope-006 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (76.700185, -7.359024) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [76.700185, -7.359024]
    peak: 1.989331
    decay: 0.1833031
risk_distance: center
vehicle:
  wheelbase_m: 2.722232
  max_lateral_accel_g: 0.563492
  speed_mps: 10.01809
  radius_m: 3.871867
  max_heading_deg: 30.008992
  curvature_model: paper
