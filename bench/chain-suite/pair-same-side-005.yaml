# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [10.985, -1.621], peak: 4.963, decay: 0.199}
  - {position: [34.415, -0.144], peak: 2.225, decay: 0.268}
vehicle: {wheelbase_m: 2.9, max_lateral_accel_g: 0.32, speed_mps: 4.8, radius_m: 2.8, max_heading_deg: 60}
