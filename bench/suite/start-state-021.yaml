# riskpath suite scenario start-state-021 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (7.126965, -5.427302) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.126965, -5.427302]
    peak: 5.429439
    decay: 0.091544
risk_distance: edge
vehicle:
  wheelbase_m: 3.088687
  max_lateral_accel_g: 0.373494
  speed_mps: 10.974173
  radius_m: 2.07735
  max_heading_deg: 51.98428
  curvature_model: lateral_accel
start_state: {offset_m: 0, heading_deg: 38.200669, curvature: 0.0198144}
