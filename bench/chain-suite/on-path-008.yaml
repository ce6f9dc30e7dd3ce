# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.725, -0.208], peak: 0.934, decay: 0.224, radius_m: 3.07}
  - {position: [33.648, 0.746], peak: 2.585, decay: 0.126}
  - {position: [41.489, -0.814], peak: 3.645, decay: 0.144, radius_m: 3.75}
vehicle: {wheelbase_m: 3.2, max_lateral_accel_g: 0.27, speed_mps: 3.73, radius_m: 2.76, max_heading_deg: 45}
