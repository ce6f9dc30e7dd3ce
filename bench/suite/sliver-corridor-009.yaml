# riskpath suite scenario sliver-corridor-009 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 2.35% beyond the clearance need on the right. Path frame: risk at (36.737714, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [36.737714, 0]
    peak: 0.175556
    decay: 0.0593452
risk_distance: center
corridor: {left_m: 2.626129, right_m: 3.469873}
vehicle:
  wheelbase_m: 2.106815
  max_lateral_accel_g: 0.346194
  speed_mps: 2.081403
  radius_m: 3.390102
  max_heading_deg: 53.358567
  curvature_model: lateral_accel
