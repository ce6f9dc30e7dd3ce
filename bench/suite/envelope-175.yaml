# riskpath suite scenario envelope-175 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (18.286561, 0.473276) m; the best-known value is in best_known.json.
frame: local
start: [-495.405931, 471.579098]
heading_deg: -105.88832
risks:
  - position: [-499.956923, 453.861571]
    peak: 0.37147
    decay: 0.0055074
risk_distance: edge
corridor: {left_m: 17.846744, right_m: 14.423677}
vehicle:
  wheelbase_m: 1.989927
  max_lateral_accel_g: 0.750928
  speed_mps: 3.089062
  radius_m: 1.989395
  max_heading_deg: 22.793359
  curvature_model: lateral_accel
