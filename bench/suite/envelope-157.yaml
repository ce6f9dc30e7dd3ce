# riskpath suite scenario envelope-157 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (56.658468, -3.451206) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [56.658468, -3.451206]
    peak: 0.537767
    decay: 0.0639591
risk_distance: edge
corridor: {left_m: 26.111361, right_m: 16.884774}
vehicle:
  wheelbase_m: 2.907627
  max_lateral_accel_g: 0.639689
  speed_mps: 6.831268
  radius_m: 0.852287
  max_heading_deg: 51.381485
  curvature_model: paper
