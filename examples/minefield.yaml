# A minefield across the global path (issue #16): six suspected devices of two classes within 40 m,
# on both sides and on the path itself. The planner passes each on the side that costs least, with
# a chain of quintic segments through one knot per risk (docs/model.md §12); the field is the sum
# of all six, and the path clears every keep-out circle.
#
# The classes' numbers are illustrative, not measured hazard data: set your own per hazard type.
frame: local
start: [0, 0]
heading_deg: 0
risk_classes:
  mine: {peak: 1.0, decay: 0.1}                   # keep-out radius: the vehicle's radius_m
  shell: {peak: 3.0, decay: 0.04, radius_m: 4.0}  # unexploded ordnance: a larger blast radius
risks:
  - {position: [10, 4.0], class: mine}
  - {position: [16, -3.5], class: mine}
  - {position: [24, 6.0], class: shell}
  - {position: [31, -4.0], class: mine}
  - {position: [38, 0.0], class: shell}
  - {position: [46, 3.5], class: mine}
risk_distance: edge
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  speed_mps: 4.0
  radius_m: 2.7
  max_heading_deg: 45
optimizer: {seed: 1}
