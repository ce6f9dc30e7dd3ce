# `riskpath simulate` on a road that bends, past several risks the sensor reaches one after another
# (issue #16; docs/simulation.md): the road runs straight for 20 m, then turns left on a 60 m
# radius. A suspected mine lies on the straight, 0.8 m left of the centre line; a fire 1.5 m right
# of it, 14 m on, where the bend begins; a second mine 2 m left, 14 m further, in the bend. The
# sensor sees 22 m, so each risk appears while the vehicle is already avoiding the one before: the
# loop plans again from the vehicle's state (offset, heading from the road, curvature) past every
# risk it has seen ahead, with the knot chain in the road's Frenet frame (docs/model.md §12, §13).
# At t = 5 s the fire's estimate moves 0.6 m further left (a refined sighting): one more replan.
# The planner keeps within the actuator's 90 deg/s (max_steer_rate_deg_s).
#
# The classes' numbers are illustrative, not measured hazard data: set your own per hazard type.
#
#   riskpath simulate examples/simulate-bend-several-risks.yaml --out bend-sim.json --plot bend-sim.png
frame: local
start: [0, 0]
global_path: [[-10, 0], [0, 0], [20, 0], [35.53, 2.02], [49.97, 8.03], [62.43, 17.56], [71.96, 30.0], [80.0, 49.0]]
risk_classes:
  mine: {peak: 1.0, decay: 0.1}                   # keep-out radius: the vehicle's radius_m
  fire: {peak: 2.0, decay: 0.05, radius_m: 3.2}   # hot air and smoke: a wider berth
risks:
  - {position: [12, 0.8], class: mine}
  - {position: [26, -1.5], class: fire}
  - {position: [39.5, 5.2], class: mine}
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  speed_mps: 4.0
  radius_m: 2.7
  max_heading_deg: 45
  max_steer_rate_deg_s: 90      # the simulated actuator's rate: plans it can follow
corridor: {left_m: 6, right_m: 6}  # the road and its verges, m either side of the centre line
sensor: {range_m: 22}
risk_updates:
  - {t_s: 5.0, risk: 1, position: [26, -0.9]}   # the fire's refined sighting
simulation: {start_before_m: 5}
optimizer: {seed: 1}
