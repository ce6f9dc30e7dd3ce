# riskpath suite scenario geodetic-002 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (37.219952, -8.370027) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: -3.7038, lat_deg: 40.4168}
heading_deg: 326.923629
risks:
  - position: {lon_deg: -3.703956699, lat_deg: 40.417122004}
    peak: 8.566645
    decay: 0.0580323
risk_distance: edge
vehicle:
  wheelbase_m: 3.374293
  max_lateral_accel_g: 0.462819
  speed_mps: 9.507776
  radius_m: 1.799676
  max_heading_deg: 25.44915
  curvature_model: lateral_accel
