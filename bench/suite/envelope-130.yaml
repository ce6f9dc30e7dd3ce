# riskpath suite scenario envelope-130 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (10.645069, 9.224479) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10.645069, 9.224479]
    peak: 0.68874
    decay: 0.0138814
risk_distance: edge
vehicle:
  wheelbase_m: 1.721012
  max_lateral_accel_g: 0.537336
  speed_mps: 2.844213
  radius_m: 3.275271
  max_heading_deg: 26.963324
  curvature_model: paper
