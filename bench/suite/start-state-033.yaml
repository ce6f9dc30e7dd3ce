# riskpath suite scenario start-state-033 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (44.515544, -1.769147) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [44.515544, -1.769147]
    peak: 0.842244
    decay: 0.0688237
risk_distance: edge
vehicle:
  wheelbase_m: 2.549101
  max_lateral_accel_g: 0.636686
  speed_mps: 10.833108
  radius_m: 1.745571
  max_heading_deg: 35.408897
  curvature_model: lateral_accel
start_state: {offset_m: -1.357579, heading_deg: 22.16761, curvature: 0.0417093}
