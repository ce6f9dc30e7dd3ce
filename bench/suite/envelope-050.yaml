# riskpath suite scenario envelope-050 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (7.644338, -2.920325) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.644338, -2.920325]
    peak: 1.159988
    decay: 0.2968377
risk_distance: edge
corridor: {left_m: 5.665882, right_m: 0}
vehicle:
  wheelbase_m: 3.394895
  max_lateral_accel_g: 0.731632
  speed_mps: 14.845902
  radius_m: 1.614501
  max_heading_deg: 47.530303
  curvature_model: paper
