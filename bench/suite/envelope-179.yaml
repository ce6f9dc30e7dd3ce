# riskpath suite scenario envelope-179 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (55.031598, -9.811876) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [55.031598, -9.811876]
    peak: 0.875545
    decay: 0.0052743
risk_distance: edge
vehicle:
  wheelbase_m: 3.189912
  max_lateral_accel_g: 0.584004
  speed_mps: 9.127978
  radius_m: 3.946955
  max_heading_deg: 34.527605
  curvature_model: lateral_accel
