# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.736, -0.693], peak: 2.515, decay: 0.094}
  - {position: [9.441, -2.534], peak: 3.376, decay: 0.094}
  - {position: [36.684, -1.601], peak: 2.335, decay: 0.243}
corridor: {left_m: 9.77, right_m: 10.31}
vehicle: {wheelbase_m: 3.45, max_lateral_accel_g: 0.53, speed_mps: 6.47, radius_m: 1.62, max_heading_deg: 45}
