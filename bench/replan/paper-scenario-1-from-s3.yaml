# Replanning benchmark (scripts/make-replan-bench): paper-scenario-1-steer-rate replanned from the
# vehicle's state 3 m along its first plan's path.
frame: local
start: [2.945892694, 0]
heading_deg: 0
risks:
  - position: [10, 0]
    peak: 1.0
    decay: 0.02
risk_distance: edge          # the paper's text; `center` reproduces its published 20.4684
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
start_state: {offset_m: 0.445582612, heading_deg: 20.290946682, curvature: 0.100918603}
