# riskpath suite scenario envelope-015 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (48.312919, 0.744831) m; the best-known value is in best_known.json.
frame: local
start: [-27.260327, -479.844489]
heading_deg: 17.935489
risks:
  - position: [18.475403, -464.258084]
    peak: 0.603532
    decay: 0.0762569
risk_distance: edge
vehicle:
  wheelbase_m: 3.937043
  max_lateral_accel_g: 0.685733
  speed_mps: 9.201033
  radius_m: 0.537252
  max_heading_deg: 32.828809
  curvature_model: paper
