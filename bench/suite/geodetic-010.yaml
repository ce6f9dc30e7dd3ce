# riskpath suite scenario geodetic-010 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (47.360708, -6.619259) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: -3.7038, lat_deg: 40.4168}
heading_deg: 184.879291
risks:
  - position: {lon_deg: -3.703925172, lat_deg: 40.416380107}
    peak: 0.521003
    decay: 0.3999829
risk_distance: edge
vehicle:
  wheelbase_m: 3.509302
  max_lateral_accel_g: 0.574827
  speed_mps: 5.903611
  radius_m: 1.958147
  max_heading_deg: 21.47059
  curvature_model: lateral_accel
