# riskpath suite scenario geodetic-011 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (15.163746, 3.950513) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 151.2093, lat_deg: -33.8688}
heading_deg: 88.776125
risks:
  - position: {lon_deg: 151.209462936, lat_deg: -33.868761472}
    peak: 0.171003
    decay: 0.0194007
risk_distance: edge
corridor: {left_m: 17.853064, right_m: 19.856441}
vehicle:
  wheelbase_m: 3.51693
  max_lateral_accel_g: 0.714506
  speed_mps: 3.708171
  radius_m: 1.201109
  max_heading_deg: 48.720566
  curvature_model: lateral_accel
