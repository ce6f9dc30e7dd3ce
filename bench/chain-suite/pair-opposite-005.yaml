# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [19.111, 2.45], peak: 3.862, decay: 0.216}
  - {position: [30.988, -1.239], peak: 3.605, decay: 0.073}
vehicle: {wheelbase_m: 3.22, max_lateral_accel_g: 0.28, speed_mps: 6.48, radius_m: 1.32, max_heading_deg: 45}
