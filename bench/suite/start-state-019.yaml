# riskpath suite scenario start-state-019 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (21.727009, -5.161633) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [21.727009, -5.161633]
    peak: 6.02977
    decay: 0.3943426
risk_distance: edge
corridor: {left_m: 22.32885, right_m: 27.907498}
vehicle:
  wheelbase_m: 2.692826
  max_lateral_accel_g: 0.247953
  speed_mps: 5.283399
  radius_m: 2.536219
  max_heading_deg: 43.767622
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 43.149392
start_state: {offset_m: 0.793178, heading_deg: -12.644775, curvature: 0.0319364}
