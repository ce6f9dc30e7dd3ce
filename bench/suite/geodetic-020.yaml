# riskpath suite scenario geodetic-020 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (44.902884, -7.768813) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 24.9384, lat_deg: 60.1699}
heading_deg: 333.091266
risks:
  - position: {lon_deg: 24.938158725, lat_deg: 60.170290944}
    peak: 0.380083
    decay: 0.0064957
risk_distance: edge
vehicle:
  wheelbase_m: 3.183403
  max_lateral_accel_g: 0.10499
  speed_mps: 1.991826
  radius_m: 3.183209
  max_heading_deg: 39.888567
  curvature_model: paper
