# riskpath suite scenario envelope-174 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (15.875169, 11.744118) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [15.875169, 11.744118]
    peak: 1.70997
    decay: 0.0960155
risk_distance: edge
corridor: {left_m: 0, right_m: 13.206871}
vehicle:
  wheelbase_m: 3.480869
  max_lateral_accel_g: 0.239522
  speed_mps: 8.809733
  radius_m: 3.347132
  max_heading_deg: 42.464586
  curvature_model: lateral_accel
