# riskpath suite scenario start-state-025 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (18.21342, -2.348742) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [18.21342, -2.348742]
    peak: 0.509613
    decay: 0.0171101
risk_distance: edge
vehicle:
  wheelbase_m: 1.73092
  max_lateral_accel_g: 0.369726
  speed_mps: 5.247211
  radius_m: 3.747248
  max_heading_deg: 46.677195
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 93.729948
start_state: {offset_m: 0.194097, heading_deg: 10.846705, curvature: 0.092123}
