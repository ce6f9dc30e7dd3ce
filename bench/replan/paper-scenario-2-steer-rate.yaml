# Replanning benchmark (scripts/make-replan-bench): examples/paper-scenario-2.yaml with the
# simulated actuator's steering-rate limit, planned by the default planner.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [8, -6]
    peak: 1.0
    decay: 0.02
risk_distance: edge          # the paper's text; `center` is the convention of its published figures
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4.0
  radius_m: 2.7
  max_heading_deg: 45
  curvature_model: paper
  max_steer_rate_deg_s: 90
optimizer: {seed: 1}
