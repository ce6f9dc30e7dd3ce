# riskpath suite scenario start-state-038 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (48.23931, 2.378402) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [48.23931, 2.378402]
    peak: 3.831772
    decay: 0.1964448
risk_distance: edge
vehicle:
  wheelbase_m: 2.027979
  max_lateral_accel_g: 0.492004
  speed_mps: 13.244139
  radius_m: 1.633344
  max_heading_deg: 44.047321
  curvature_model: lateral_accel
start_state: {offset_m: -0.521953, heading_deg: 26.147847, curvature: -0.0171259}
