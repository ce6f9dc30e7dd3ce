# riskpath suite scenario geodetic-015 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (46.301232, 6.683763) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 18.4241, lat_deg: -33.9249}
heading_deg: 281.04775
risks:
  - position: {lon_deg: 18.42359469, lat_deg: -33.92487915}
    peak: 1.387581
    decay: 0.1041095
risk_distance: edge
vehicle:
  wheelbase_m: 1.164105
  max_lateral_accel_g: 0.593487
  speed_mps: 5.803414
  radius_m: 1.096914
  max_heading_deg: 52.29325
  curvature_model: lateral_accel
