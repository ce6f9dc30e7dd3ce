# riskpath suite scenario envelope-029 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (55.882639, -9.086897) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [55.882639, -9.086897]
    peak: 0.101522
    decay: 0.0566201
risk_distance: edge
vehicle:
  wheelbase_m: 3.816103
  max_lateral_accel_g: 0.607629
  speed_mps: 4.456594
  radius_m: 3.00884
  max_heading_deg: 57.925002
  curvature_model: paper
