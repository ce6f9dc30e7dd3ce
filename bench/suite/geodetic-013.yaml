# riskpath suite scenario geodetic-013 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (64.451142, -0.712769) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: -47.8825, lat_deg: -15.7942}
heading_deg: 91.763518
risks:
  - position: {lon_deg: -47.881898948, lat_deg: -15.794224363}
    peak: 3.231542
    decay: 0.2555219
risk_distance: edge
vehicle:
  wheelbase_m: 2.896193
  max_lateral_accel_g: 0.663628
  speed_mps: 5.265423
  radius_m: 2.096199
  max_heading_deg: 38.998066
  curvature_model: lateral_accel
