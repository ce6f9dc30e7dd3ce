# riskpath suite scenario start-state-020 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (10.727063, 6.455157) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10.727063, 6.455157]
    peak: 1.139751
    decay: 0.0727379
risk_distance: center
vehicle:
  wheelbase_m: 3.138398
  max_lateral_accel_g: 0.383679
  speed_mps: 1.481389
  radius_m: 0.776131
  max_heading_deg: 25.824008
  curvature_model: paper
start_state: {offset_m: 0.08778, heading_deg: 17.140022, curvature: 0.125871}
