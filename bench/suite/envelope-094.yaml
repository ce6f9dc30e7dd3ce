# riskpath suite scenario envelope-094 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (41.821659, -1.478396) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [41.821659, -1.478396]
    peak: 3.788357
    decay: 0.0154997
risk_distance: edge
corridor: {left_m: 0.273435, right_m: 4.980907}
vehicle:
  wheelbase_m: 1.615991
  max_lateral_accel_g: 0.23764
  speed_mps: 3.117976
  radius_m: 1.638388
  max_heading_deg: 44.923355
  curvature_model: lateral_accel
