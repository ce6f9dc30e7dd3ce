# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [13.367, 0.165], peak: 3.226, decay: 0.277}
  - {position: [20.404, -2.597], peak: 4.702, decay: 0.073}
  - {position: [33.937, 2.454], peak: 3.946, decay: 0.116}
corridor: {left_m: 10.16, right_m: 8.96}
vehicle: {wheelbase_m: 3.1, max_lateral_accel_g: 0.53, speed_mps: 2.98, radius_m: 2.44, max_heading_deg: 45}
