# riskpath suite scenario start-state-029 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (54.933379, -6.03507) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [54.933379, -6.03507]
    peak: 0.894869
    decay: 0.4198826
risk_distance: edge
vehicle:
  wheelbase_m: 2.530943
  max_lateral_accel_g: 0.768197
  speed_mps: 2.870047
  radius_m: 1.147223
  max_heading_deg: 28.922551
  curvature_model: paper
start_state: {offset_m: 1.13941, heading_deg: -23.122375, curvature: -0.0923996}
