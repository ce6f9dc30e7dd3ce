# `riskpath simulate`: a risk whose estimated position moves twice during the approach
# (docs/simulation.md). The true centre is risks[0].position; the sensor first reports it poorly,
# on the other side of the global path, then refines it twice (risk_updates), each report with
# 5 cm of seeded Gaussian noise. The vehicle is the paper's (§6) with the consistent curvature
# limit (curvature_model: lateral_accel), so it also stays within its 0.4 g.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [12, 0.6]      # true centre; the default sensor range (its distance from the start,
    peak: 1.0                # 12.015 m) makes the detection happen at the start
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
  - {t_s: 0.0, position: [11.2, -0.5]}   # the first sighting (used at the detection, t = 1.25 s)
  - {t_s: 1.3, position: [11.8, 0.3]}    # 0.2 m into the first path: still on the global path, replanned
  - {t_s: 2.5, position: [12.0, 0.6]}    # on the avoidance curve: kept, since the curve clears it
simulation: {start_before_m: 5}
optimizer: {seed: 1}
