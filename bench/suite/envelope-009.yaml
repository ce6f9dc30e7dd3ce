# riskpath suite scenario envelope-009 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (24.723962, -2.093979) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [24.723962, -2.093979]
    peak: 2.182102
    decay: 0.0209984
risk_distance: edge
corridor: {left_m: 0.699045, right_m: 0.174581}
vehicle:
  wheelbase_m: 2.748741
  max_lateral_accel_g: 0.42818
  speed_mps: 4.533535
  radius_m: 2.221486
  max_heading_deg: 33.019372
  curvature_model: paper
