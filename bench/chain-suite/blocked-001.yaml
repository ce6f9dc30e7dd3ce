# chain suite: blocked (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [23.432, 0.0], peak: 1.835, decay: 0.165}
  - {position: [34.486, -0.228], peak: 3.008, decay: 0.039}
corridor: {left_m: 1.12, right_m: 1.21}
vehicle: {wheelbase_m: 3.44, max_lateral_accel_g: 0.39, speed_mps: 3.55, radius_m: 2.39, max_heading_deg: 45}
