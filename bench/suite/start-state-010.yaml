# riskpath suite scenario start-state-010 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature), steering-rate limit. Path frame: risk at (46.769335, -5.417042) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [46.769335, -5.417042]
    peak: 2.123115
    decay: 0.050458
risk_distance: edge
vehicle:
  wheelbase_m: 3.887231
  max_lateral_accel_g: 0.266617
  speed_mps: 4.028832
  radius_m: 3.068638
  max_heading_deg: 40.075477
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 96.725816
start_state: {offset_m: -1.542417, heading_deg: -27.963129, curvature: 0.0606171}
