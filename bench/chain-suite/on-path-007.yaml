# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.721, 0.016], peak: 3.264, decay: 0.171}
  - {position: [24.796, 0.993], peak: 2.577, decay: 0.044, radius_m: 1.03}
  - {position: [45.736, -0.595], peak: 2.68, decay: 0.227}
vehicle: {wheelbase_m: 2.6, max_lateral_accel_g: 0.32, speed_mps: 6.43, radius_m: 1.71, max_heading_deg: 45}
