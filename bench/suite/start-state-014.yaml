# riskpath suite scenario start-state-014 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (54.703541, 4.604122) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [54.703541, 4.604122]
    peak: 6.609745
    decay: 0.030559
risk_distance: edge
vehicle:
  wheelbase_m: 2.727646
  max_lateral_accel_g: 0.618848
  speed_mps: 8.798172
  radius_m: 1.127945
  max_heading_deg: 57.043835
  curvature_model: lateral_accel
start_state: {offset_m: -2.955036, heading_deg: 5.196877, curvature: -0.010466}
