# Two hazards 15 m apart on opposite sides of the global path (issue #16): a fire 1.5 m to the
# left and a suspected mine 1 m to the right. The planner passes each on the side that costs least,
# with a chain of quintic segments through one knot per risk (docs/model.md §12). The field is the
# sum of both risks' fields; the path must clear each keep-out circle.
#
# The classes' numbers are illustrative, not measured hazard data: set your own per hazard type.
frame: local
start: [0, 0]
heading_deg: 0
risk_classes:
  fire: {peak: 2.0, decay: 0.05, radius_m: 3.5}   # hot air and smoke: a wider berth
  mine: {peak: 1.0, decay: 0.1}                   # keep-out radius: the vehicle's radius_m
risks:
  - {position: [12, 1.5], class: fire}
  - {position: [27, -1.0], class: mine}
risk_distance: edge
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  speed_mps: 4.0
  radius_m: 2.7
  max_heading_deg: 45
optimizer: {seed: 1}
