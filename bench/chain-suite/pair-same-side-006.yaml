# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [16.21, -0.38], peak: 4.967, decay: 0.055}
  - {position: [25.35, -2.428], peak: 2.165, decay: 0.283}
vehicle: {wheelbase_m: 3.31, max_lateral_accel_g: 0.49, speed_mps: 5.56, radius_m: 1.28, max_heading_deg: 40}
