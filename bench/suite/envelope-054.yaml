# riskpath suite scenario envelope-054 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (59.342509, -5.03276) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [59.342509, -5.03276]
    peak: 0.186992
    decay: 0.0051057
risk_distance: edge
vehicle:
  wheelbase_m: 3.125389
  max_lateral_accel_g: 0.388942
  speed_mps: 4.695435
  radius_m: 0.834277
  max_heading_deg: 57.613133
  curvature_model: lateral_accel
