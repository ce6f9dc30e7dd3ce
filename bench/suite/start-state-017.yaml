# riskpath suite scenario start-state-017 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (32.536427, -6.875688) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [32.536427, -6.875688]
    peak: 0.226989
    decay: 0.1937395
risk_distance: edge
corridor: {left_m: 9.941402, right_m: 0}
vehicle:
  wheelbase_m: 1.377516
  max_lateral_accel_g: 0.705365
  speed_mps: 8.567703
  radius_m: 1.636621
  max_heading_deg: 29.175695
  curvature_model: lateral_accel
start_state: {offset_m: 2.429895, heading_deg: 10.890705, curvature: 0.036782}
