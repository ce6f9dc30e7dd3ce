# riskpath suite scenario infeasible-strip-010 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (33.319132, 1.905935) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [33.319132, 1.905935]
    peak: 4.180768
    decay: 0.312178
risk_distance: center
corridor: {left_m: 3.366535, right_m: 0.039847}
vehicle:
  wheelbase_m: 2.228249
  max_lateral_accel_g: 0.281453
  speed_mps: 4.500472
  radius_m: 1.992473
  max_heading_deg: 25.925195
  curvature_model: lateral_accel
