# riskpath suite scenario geodetic-018 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (49.540687, 7.20898) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: -3.7038, lat_deg: 40.4168}
heading_deg: 339.627193
risks:
  - position: {lon_deg: -3.70408283, lat_deg: 40.417195633}
    peak: 0.999457
    decay: 0.0911379
risk_distance: edge
corridor: {left_m: 25.213482, right_m: 28.661888}
vehicle:
  wheelbase_m: 3.972672
  max_lateral_accel_g: 0.163932
  speed_mps: 10.748443
  radius_m: 1.213264
  max_heading_deg: 55.296145
  curvature_model: lateral_accel
