# riskpath suite scenario start-state-037 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (48.800593, -6.692802) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [48.800593, -6.692802]
    peak: 0.126426
    decay: 0.0497474
risk_distance: edge
vehicle:
  wheelbase_m: 2.426154
  max_lateral_accel_g: 0.746164
  speed_mps: 10.371654
  radius_m: 3.737476
  max_heading_deg: 30.795994
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 179.239119
start_state: {offset_m: -2.166278, heading_deg: 5.33419, curvature: 0.0203894}
