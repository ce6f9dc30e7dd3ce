# riskpath suite scenario start-state-015 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (18.987093, 1.826066) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [18.987093, 1.826066]
    peak: 0.311358
    decay: 0.0143637
risk_distance: edge
vehicle:
  wheelbase_m: 1.403834
  max_lateral_accel_g: 0.155823
  speed_mps: 3.190156
  radius_m: 0.742196
  max_heading_deg: 29.007394
  curvature_model: paper
start_state: {offset_m: 2.103071, heading_deg: -18.941308, curvature: -0.0535009}
