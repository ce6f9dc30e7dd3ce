# riskpath suite scenario geodetic-014 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (77.101657, -3.10194) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: -105, lat_deg: 40}
heading_deg: 299.275299
risks:
  - position: {lon_deg: -105.000769814, lat_deg: 40.000363931}
    peak: 9.094655
    decay: 0.3415691
risk_distance: edge
corridor: {left_m: 13.180908, right_m: 0}
vehicle:
  wheelbase_m: 1.315554
  max_lateral_accel_g: 0.258162
  speed_mps: 7.542956
  radius_m: 3.621596
  max_heading_deg: 39.441255
  curvature_model: lateral_accel
