# riskpath suite scenario geodetic-005 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (36.356725, -2.865039) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: -47.8825, lat_deg: -15.7942}
heading_deg: 51.162635
risks:
  - position: {lon_deg: -47.882218918, lat_deg: -15.794014127}
    peak: 2.545618
    decay: 0.0073015
risk_distance: edge
vehicle:
  wheelbase_m: 1.21096
  max_lateral_accel_g: 0.492886
  speed_mps: 7.18743
  radius_m: 2.551445
  max_heading_deg: 43.660343
  curvature_model: paper
