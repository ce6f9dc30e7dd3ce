# riskpath suite scenario geodetic-019 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (31.498305, -1.350363) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 151.2093, lat_deg: -33.8688}
heading_deg: 106.079788
risks:
  - position: {lon_deg: 151.209623064, lat_deg: -33.868890352}
    peak: 3.224887
    decay: 0.0132909
risk_distance: edge
vehicle:
  wheelbase_m: 3.607603
  max_lateral_accel_g: 0.740598
  speed_mps: 9.09906
  radius_m: 3.929934
  max_heading_deg: 37.334249
  curvature_model: paper
