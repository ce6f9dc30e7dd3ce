# riskpath suite scenario infeasible-strip-003 (category infeasible-strip; scripts/make-suite --seed 20250126)
# infeasible: every h in the corridor is within R_V of the risk. Path frame: risk at (57.042509, 0.594228) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [57.042509, 0.594228]
    peak: 1.290078
    decay: 0.041603
risk_distance: edge
corridor: {left_m: 0.324364, right_m: 0.38757}
vehicle:
  wheelbase_m: 1.657706
  max_lateral_accel_g: 0.677778
  speed_mps: 3.896342
  radius_m: 1.680587
  max_heading_deg: 43.468932
  curvature_model: paper
