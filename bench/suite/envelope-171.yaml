# riskpath suite scenario envelope-171 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (44.79169, -5.244149) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [44.79169, -5.244149]
    peak: 0.657749
    decay: 0.0153045
risk_distance: edge
corridor: {left_m: 22.124422, right_m: 20.121673}
vehicle:
  wheelbase_m: 3.894517
  max_lateral_accel_g: 0.145406
  speed_mps: 5.975737
  radius_m: 3.96192
  max_heading_deg: 36.953974
  curvature_model: lateral_accel
