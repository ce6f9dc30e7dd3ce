# riskpath suite scenario start-state-012 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (36.879039, -0.685977) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [36.879039, -0.685977]
    peak: 1.757029
    decay: 0.2726157
risk_distance: edge
vehicle:
  wheelbase_m: 3.72409
  max_lateral_accel_g: 0.47524
  speed_mps: 8.041309
  radius_m: 3.892307
  max_heading_deg: 55.935827
  curvature_model: paper
start_state: {offset_m: 1.076301, heading_deg: -22.295761, curvature: -0.043288}
