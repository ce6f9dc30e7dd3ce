# riskpath suite scenario envelope-110 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (24.984796, 2.997626) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [24.984796, 2.997626]
    peak: 0.133272
    decay: 0.0334033
risk_distance: edge
corridor: {left_m: 0.273693, right_m: 1.974938}
vehicle:
  wheelbase_m: 1.597293
  max_lateral_accel_g: 0.75548
  speed_mps: 11.597538
  radius_m: 0.784636
  max_heading_deg: 59.878659
  curvature_model: lateral_accel
