# riskpath suite scenario envelope-017 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (58.710624, -10.832874) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [58.710624, -10.832874]
    peak: 0.362895
    decay: 0.0814226
risk_distance: center
corridor: {left_m: 0.31516, right_m: 15.422421}
vehicle:
  wheelbase_m: 2.565287
  max_lateral_accel_g: 0.272699
  speed_mps: 14.845483
  radius_m: 3.82494
  max_heading_deg: 54.425594
  curvature_model: paper
