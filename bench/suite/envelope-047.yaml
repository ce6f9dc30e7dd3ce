# riskpath suite scenario envelope-047 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (37.842139, -7.62811) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [37.842139, -7.62811]
    peak: 0.687898
    decay: 0.1938484
risk_distance: edge
corridor: {left_m: 23.182654, right_m: 22.493758}
vehicle:
  wheelbase_m: 1.32388
  max_lateral_accel_g: 0.778116
  speed_mps: 8.767619
  radius_m: 3.087622
  max_heading_deg: 34.494101
  curvature_model: lateral_accel
