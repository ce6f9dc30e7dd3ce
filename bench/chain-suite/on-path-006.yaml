# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [18.737, 0.364], peak: 2.423, decay: 0.266, radius_m: 2.83}
  - {position: [28.08, 0.128], peak: 1.072, decay: 0.031, radius_m: 2.09}
vehicle: {wheelbase_m: 3.29, max_lateral_accel_g: 0.41, speed_mps: 5.14, radius_m: 1.55, max_heading_deg: 45}
