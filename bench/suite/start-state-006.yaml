# riskpath suite scenario start-state-006 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (13.510006, -5.49093) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [13.510006, -5.49093]
    peak: 1.958398
    decay: 0.2437815
risk_distance: edge
vehicle:
  wheelbase_m: 1.532053
  max_lateral_accel_g: 0.770496
  speed_mps: 10.208509
  radius_m: 3.67933
  max_heading_deg: 54.27046
  curvature_model: paper
start_state: {offset_m: 0, heading_deg: 27.541867, curvature: 0.01809}
