# riskpath suite scenario geodetic-017 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (74.074505, -5.66285) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 108.2689, lat_deg: 34.5297}
heading_deg: 63.303405
risks:
  - position: {lon_deg: 108.269648547, lat_deg: 34.52995439}
    peak: 4.579587
    decay: 0.0440547
risk_distance: edge
corridor: {left_m: 0, right_m: 5.281811}
vehicle:
  wheelbase_m: 3.126185
  max_lateral_accel_g: 0.436705
  speed_mps: 13.112561
  radius_m: 2.609841
  max_heading_deg: 47.503619
  curvature_model: lateral_accel
