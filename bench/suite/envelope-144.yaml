# riskpath suite scenario envelope-144 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (28.607402, 9.574328) m; the best-known value is in best_known.json.
frame: local
start: [-117.01951, 166.340106]
heading_deg: 115.620933
risks:
  - position: [-138.022714, 187.994588]
    peak: 2.313599
    decay: 0.2109369
risk_distance: edge
corridor: {left_m: 0, right_m: 14.427964}
vehicle:
  wheelbase_m: 2.783951
  max_lateral_accel_g: 0.104085
  speed_mps: 6.147099
  radius_m: 2.203865
  max_heading_deg: 33.85758
  curvature_model: lateral_accel
