# riskpath suite scenario envelope-023 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (36.993637, -5.038338) m; the best-known value is in best_known.json.
frame: local
start: [42.392458, -359.415688]
heading_deg: -129.732793
risks:
  - position: [14.871174, -384.644499]
    peak: 1.922883
    decay: 0.0251288
risk_distance: edge
corridor: {left_m: 1.342555, right_m: 1.04317}
vehicle:
  wheelbase_m: 2.735866
  max_lateral_accel_g: 0.556434
  speed_mps: 5.044604
  radius_m: 2.998379
  max_heading_deg: 32.124738
  curvature_model: lateral_accel
