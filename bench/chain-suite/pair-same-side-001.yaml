# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [18.625, -1.673], peak: 0.762, decay: 0.069}
  - {position: [28.088, -3.267], peak: 2.219, decay: 0.183}
vehicle: {wheelbase_m: 3.39, max_lateral_accel_g: 0.35, speed_mps: 3.28, radius_m: 1.85, max_heading_deg: 60}
