# Replanning benchmark (scripts/make-replan-bench): paper-scenario-2-steer-rate replanned from the
# vehicle's state 5 m along its first plan's path.
frame: local
start: [4.982082251, 0]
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
start_state: {offset_m: 0.385223940, heading_deg: 2.955188029, curvature: -0.022044562}
