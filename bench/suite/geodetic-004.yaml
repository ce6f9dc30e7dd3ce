# riskpath suite scenario geodetic-004 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (54.750859, -1.710742) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 24.9384, lat_deg: 60.1699}
heading_deg: 191.672114
risks:
  - position: {lon_deg: 24.93817029, lat_deg: 60.169421855}
    peak: 1.073047
    decay: 0.0218986
risk_distance: center
vehicle:
  wheelbase_m: 3.373743
  max_lateral_accel_g: 0.593482
  speed_mps: 6.448814
  radius_m: 1.237646
  max_heading_deg: 47.710012
  curvature_model: lateral_accel
