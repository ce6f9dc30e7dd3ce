# riskpath suite scenario envelope-100 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (38.331649, 4.444262) m; the best-known value is in best_known.json.
frame: local
start: [-100.68005, -91.968018]
heading_deg: -96.741942
risks:
  - position: [-100.766568, -130.556349]
    peak: 5.478454
    decay: 0.4666682
risk_distance: edge
corridor: {left_m: 18.21098, right_m: 29.320506}
vehicle:
  wheelbase_m: 1.67976
  max_lateral_accel_g: 0.115898
  speed_mps: 10.276052
  radius_m: 2.726249
  max_heading_deg: 38.171449
  curvature_model: paper
