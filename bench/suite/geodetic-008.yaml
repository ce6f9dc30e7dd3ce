# riskpath suite scenario geodetic-008 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (53.762392, 9.371197) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 139.6917, lat_deg: 35.6895}
heading_deg: 227.384176
risks:
  - position: {lon_deg: 139.691333001, lat_deg: 35.689109766}
    peak: 4.49666
    decay: 0.3102623
risk_distance: edge
corridor: {left_m: 0, right_m: 9.399283}
vehicle:
  wheelbase_m: 3.894355
  max_lateral_accel_g: 0.508781
  speed_mps: 3.254945
  radius_m: 2.300202
  max_heading_deg: 39.573159
  curvature_model: lateral_accel
