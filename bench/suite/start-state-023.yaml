# riskpath suite scenario start-state-023 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (41.262746, -5.203823) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [41.262746, -5.203823]
    peak: 1.093331
    decay: 0.0611881
risk_distance: edge
vehicle:
  wheelbase_m: 3.184835
  max_lateral_accel_g: 0.111234
  speed_mps: 3.611094
  radius_m: 0.886412
  max_heading_deg: 22.151232
  curvature_model: lateral_accel
start_state: {offset_m: 0.022022, heading_deg: -17.629559, curvature: -0.038165}
