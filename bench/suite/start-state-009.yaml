# riskpath suite scenario start-state-009 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (17.331143, -1.749965) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [17.331143, -1.749965]
    peak: 7.99738
    decay: 0.3628859
risk_distance: edge
vehicle:
  wheelbase_m: 2.824775
  max_lateral_accel_g: 0.680971
  speed_mps: 13.801522
  radius_m: 3.535904
  max_heading_deg: 58.001994
  curvature_model: lateral_accel
start_state: {offset_m: -0.186175, heading_deg: 8.766659, curvature: -0.0183896}
