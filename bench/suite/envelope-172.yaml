# riskpath suite scenario envelope-172 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (40.737803, -6.091024) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [40.737803, -6.091024]
    peak: 7.604879
    decay: 0.0631154
risk_distance: edge
corridor: {left_m: 1.397964, right_m: 8.685456}
vehicle:
  wheelbase_m: 1.777933
  max_lateral_accel_g: 0.730629
  speed_mps: 12.1366
  radius_m: 1.523135
  max_heading_deg: 40.102666
  curvature_model: paper
