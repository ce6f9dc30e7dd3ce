# riskpath suite scenario envelope-160 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (23.518036, 8.667291) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [23.518036, 8.667291]
    peak: 5.087554
    decay: 0.0108459
risk_distance: edge
vehicle:
  wheelbase_m: 3.943032
  max_lateral_accel_g: 0.547689
  speed_mps: 3.94316
  radius_m: 2.656165
  max_heading_deg: 38.735748
  curvature_model: paper
