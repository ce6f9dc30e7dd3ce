# riskpath suite scenario geodetic-016 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (25.130297, 7.724223) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 139.6917, lat_deg: 35.6895}
heading_deg: 262.102949
risks:
  - position: {lon_deg: 139.691436723, lat_deg: 35.689399924}
    peak: 0.167713
    decay: 0.0181021
risk_distance: edge
vehicle:
  wheelbase_m: 3.880845
  max_lateral_accel_g: 0.499076
  speed_mps: 9.341023
  radius_m: 0.870858
  max_heading_deg: 24.417546
  curvature_model: lateral_accel
