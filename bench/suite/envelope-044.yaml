# riskpath suite scenario envelope-044 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.601778, 2.251058) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.601778, 2.251058]
    peak: 3.10958
    decay: 0.0369667
risk_distance: edge
vehicle:
  wheelbase_m: 1.307051
  max_lateral_accel_g: 0.617238
  speed_mps: 11.072359
  radius_m: 0.841836
  max_heading_deg: 52.727152
  curvature_model: lateral_accel
