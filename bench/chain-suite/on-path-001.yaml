# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [25.32, 0.642], peak: 0.729, decay: 0.169, radius_m: 2.95}
  - {position: [45.523, 0.595], peak: 3.737, decay: 0.297, radius_m: 3.17}
vehicle: {wheelbase_m: 2.93, max_lateral_accel_g: 0.37, speed_mps: 2.66, radius_m: 2.84, max_heading_deg: 45}
