# riskpath suite scenario start-state-008 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (52.445677, -0.006001) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [52.445677, -0.006001]
    peak: 0.409804
    decay: 0.1079628
risk_distance: edge
vehicle:
  wheelbase_m: 3.827845
  max_lateral_accel_g: 0.42246
  speed_mps: 6.445469
  radius_m: 3.409532
  max_heading_deg: 57.702516
  curvature_model: paper
start_state: {offset_m: -2.810467, heading_deg: -39.231198, curvature: 0.0598391}
