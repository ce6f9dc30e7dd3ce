# riskpath suite scenario start-state-039 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (31.495282, 1.10138) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [31.495282, 1.10138]
    peak: 3.440235
    decay: 0.0098655
risk_distance: edge
vehicle:
  wheelbase_m: 1.171874
  max_lateral_accel_g: 0.140289
  speed_mps: 14.418713
  radius_m: 0.894659
  max_heading_deg: 31.596104
  curvature_model: paper
start_state: {offset_m: -2.862144, heading_deg: -6.505096, curvature: 0.0028692}
