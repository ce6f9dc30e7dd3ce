# riskpath suite scenario geodetic-007 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (61.429368, -4.447176) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 18.4241, lat_deg: -33.9249}
heading_deg: 118.888654
risks:
  - position: {lon_deg: 18.424658439, lat_deg: -33.925202655}
    peak: 0.10994
    decay: 0.0418813
risk_distance: edge
corridor: {left_m: 1.729827, right_m: 0.578331}
vehicle:
  wheelbase_m: 2.322899
  max_lateral_accel_g: 0.687976
  speed_mps: 11.688833
  radius_m: 2.940134
  max_heading_deg: 55.457613
  curvature_model: lateral_accel
