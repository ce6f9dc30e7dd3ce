# riskpath suite scenario start-state-022 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (50.892274, -2.488055) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [50.892274, -2.488055]
    peak: 2.262184
    decay: 0.0712044
risk_distance: edge
vehicle:
  wheelbase_m: 3.732273
  max_lateral_accel_g: 0.792121
  speed_mps: 5.81523
  radius_m: 0.660132
  max_heading_deg: 37.041755
  curvature_model: paper
  max_steer_rate_deg_s: 93.17464
start_state: {offset_m: -0.546178, heading_deg: -28.712803, curvature: 0.0304974}
