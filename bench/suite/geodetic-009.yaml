# riskpath suite scenario geodetic-009 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (33.66218, 0.275182) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 108.2689, lat_deg: 34.5297}
heading_deg: 196.320657
risks:
  - position: {lon_deg: 108.26879984, lat_deg: 34.529408082}
    peak: 0.705517
    decay: 0.0745945
risk_distance: edge
vehicle:
  wheelbase_m: 3.243636
  max_lateral_accel_g: 0.768941
  speed_mps: 7.254414
  radius_m: 3.866231
  max_heading_deg: 37.908605
  curvature_model: lateral_accel
