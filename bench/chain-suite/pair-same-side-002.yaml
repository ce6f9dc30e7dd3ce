# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [17.312, -2.464], peak: 2.081, decay: 0.279}
  - {position: [25.951, -2.759], peak: 3.267, decay: 0.046}
vehicle: {wheelbase_m: 2.97, max_lateral_accel_g: 0.31, speed_mps: 6.3, radius_m: 2.38, max_heading_deg: 45}
