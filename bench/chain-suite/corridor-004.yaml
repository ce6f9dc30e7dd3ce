# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [18.196, -0.179], peak: 1.647, decay: 0.14}
  - {position: [21.172, -2.348], peak: 4.402, decay: 0.209}
  - {position: [38.895, -1.088], peak: 0.977, decay: 0.17}
corridor: {left_m: 11.73, right_m: 4.54}
vehicle: {wheelbase_m: 3.41, max_lateral_accel_g: 0.6, speed_mps: 2.01, radius_m: 1.31, max_heading_deg: 45}
