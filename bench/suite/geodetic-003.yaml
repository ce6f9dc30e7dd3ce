# riskpath suite scenario geodetic-003 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (40.798009, -4.685841) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 151.2093, lat_deg: -33.8688}
heading_deg: 178.542504
risks:
  - position: {lon_deg: 151.209260588, lat_deg: -33.86916877}
    peak: 0.538595
    decay: 0.3356564
risk_distance: edge
vehicle:
  wheelbase_m: 1.176161
  max_lateral_accel_g: 0.696803
  speed_mps: 7.419286
  radius_m: 2.410742
  max_heading_deg: 45.193882
  curvature_model: paper
