# `riskpath simulate`: a replan from the avoidance curve (docs/simulation.md). The sensor first
# reports the risk 0.4 m left of the global path, so the first plan passes on the right; at
# t = 2.0 s, 3 m into that curve (0.3 m off the global path, heading -11.5 deg), the estimate
# moves to the true centre, 0.9 m right of the global path, which the first curve would pass
# too close. The loop plans again from the vehicle's offset, heading and steering curvature
# (start_state) and rejoins. The planner keeps within the actuator's 90 deg/s (max_steer_rate_deg_s).
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [14, -0.9]     # true centre
    peak: 1.0
    decay: 0.02
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4.0
  radius_m: 2.7
  curvature_model: lateral_accel
  max_steer_rate_deg_s: 90      # the simulated actuator's rate: plans it can follow
sensor: {noise_m: 0.05, seed: 3}
risk_updates:
  - {t_s: 0.0, position: [14, 0.4]}    # the first sighting (used at the detection)
  - {t_s: 2.0, position: [14, -0.9]}   # on the curve: replanned from the vehicle's state
simulation: {start_before_m: 5}
optimizer: {seed: 1}
