# riskpath suite scenario geodetic-001 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (72.949689, -6.299921) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 108.2689, lat_deg: 34.5297}
heading_deg: 274.082202
risks:
  - position: {lon_deg: 108.268112306, lat_deg: 34.52980346}
    peak: 0.917287
    decay: 0.0554501
risk_distance: edge
corridor: {left_m: 23.536812, right_m: 27.366341}
vehicle:
  wheelbase_m: 1.878583
  max_lateral_accel_g: 0.672976
  speed_mps: 1.722033
  radius_m: 2.105673
  max_heading_deg: 31.264782
  curvature_model: lateral_accel
