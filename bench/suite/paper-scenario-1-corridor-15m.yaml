# riskpath suite scenario paper-scenario-1-corridor-15m (category paper-scenario-1; scripts/make-suite --seed 20250126)
# paper scenario 1 (examples/paper-scenario-1.yaml) with a 15 m corridor each side. Path frame: risk at (10, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10, 0]
    peak: 1
    decay: 0.02
risk_distance: edge
corridor: {left_m: 15, right_m: 15}
vehicle:
  wheelbase_m: 3
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4
  radius_m: 2.7
  max_heading_deg: 45
  curvature_model: paper
