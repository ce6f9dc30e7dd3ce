# riskpath suite scenario envelope-028 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (51.134653, -1.333588) m; the best-known value is in best_known.json.
frame: local
start: [-59.738759, 181.127347]
heading_deg: -166.776501
risks:
  - position: [-109.822644, 170.728516]
    peak: 3.823216
    decay: 0.0409259
risk_distance: edge
vehicle:
  wheelbase_m: 2.092446
  max_lateral_accel_g: 0.51973
  speed_mps: 2.093792
  radius_m: 2.250961
  max_heading_deg: 45.201845
  curvature_model: paper
