# riskpath suite scenario envelope-022 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (31.086615, 4.985428) m; the best-known value is in best_known.json.
frame: local
start: [-198.984746, 24.522414]
heading_deg: -109.024928
risks:
  - position: [-204.405237, -6.491299]
    peak: 0.484921
    decay: 0.0069796
risk_distance: edge
corridor: {left_m: 0, right_m: 13.436244}
vehicle:
  wheelbase_m: 1.543129
  max_lateral_accel_g: 0.702471
  speed_mps: 2.472405
  radius_m: 2.250774
  max_heading_deg: 21.988481
  curvature_model: lateral_accel
