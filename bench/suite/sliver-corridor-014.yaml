# riskpath suite scenario sliver-corridor-014 (category sliver-corridor; scripts/make-suite --seed 20250126)
# thin sliver: corridor 0.56% beyond the clearance need on the left. Path frame: risk at (57.869645, -1.031643) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [57.869645, -1.031643]
    peak: 0.171822
    decay: 0.1765671
risk_distance: edge
corridor: {left_m: 2.52436, right_m: 0}
vehicle:
  wheelbase_m: 1.867317
  max_lateral_accel_g: 0.739889
  speed_mps: 3.170059
  radius_m: 3.536294
  max_heading_deg: 45.830663
  curvature_model: paper
