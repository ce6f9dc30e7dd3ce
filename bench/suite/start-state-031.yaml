# riskpath suite scenario start-state-031 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (56.920395, 7.241345) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [56.920395, 7.241345]
    peak: 0.37182
    decay: 0.0419963
risk_distance: edge
corridor: {left_m: 0, right_m: 2.280996}
vehicle:
  wheelbase_m: 3.272226
  max_lateral_accel_g: 0.477393
  speed_mps: 1.823009
  radius_m: 1.474051
  max_heading_deg: 41.520423
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 159.122163
start_state: {offset_m: 0, heading_deg: -7.854331, curvature: 0.1803075}
