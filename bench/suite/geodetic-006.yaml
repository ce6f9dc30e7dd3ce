# riskpath suite scenario geodetic-006 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (21.507405, -4.496175) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: -105, lat_deg: 40}
heading_deg: 260.908046
risks:
  - position: {lon_deg: -105.000257017, lat_deg: 40.000009376}
    peak: 0.443335
    decay: 0.0128712
risk_distance: edge
vehicle:
  wheelbase_m: 3.261785
  max_lateral_accel_g: 0.719704
  speed_mps: 5.899195
  radius_m: 1.121114
  max_heading_deg: 55.813507
  curvature_model: lateral_accel
