# riskpath suite scenario geodetic-012 (category geodetic; scripts/make-suite --seed 20250126)
# geodetic frame (WGS84 lon/lat, azimuth). Path frame: risk at (3.556456, -10.008355) m; the best-known value is in best_known.json.
frame: geodetic
start: {lon_deg: 24.9384, lat_deg: 60.1699}
heading_deg: 251.72585
risks:
  - position: {lon_deg: 24.938282635, lat_deg: 60.16997529}
    peak: 0.122084
    decay: 0.0676019
risk_distance: edge
corridor: {left_m: 0, right_m: 7.832248}
vehicle:
  wheelbase_m: 1.499924
  max_lateral_accel_g: 0.753709
  speed_mps: 5.339564
  radius_m: 0.926324
  max_heading_deg: 24.827662
  curvature_model: lateral_accel
