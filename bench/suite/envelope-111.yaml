# riskpath suite scenario envelope-111 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (65.545628, 5.933612) m; the best-known value is in best_known.json.
frame: local
start: [154.16962, -185.870067]
heading_deg: 34.341599
risks:
  - position: [204.942617, -143.994777]
    peak: 0.219769
    decay: 0.0100347
risk_distance: edge
vehicle:
  wheelbase_m: 3.355361
  max_lateral_accel_g: 0.1787
  speed_mps: 4.328358
  radius_m: 1.123826
  max_heading_deg: 37.915045
  curvature_model: lateral_accel
