# riskpath suite scenario start-state-002 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (54.873368, -1.86772) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [54.873368, -1.86772]
    peak: 0.154944
    decay: 0.0102965
risk_distance: center
corridor: {left_m: 14.870261, right_m: 18.435462}
vehicle:
  wheelbase_m: 2.055071
  max_lateral_accel_g: 0.725167
  speed_mps: 14.475897
  radius_m: 2.599912
  max_heading_deg: 37.30084
  curvature_model: lateral_accel
start_state: {offset_m: -2.791717, heading_deg: 28.601712, curvature: 0.0159477}
