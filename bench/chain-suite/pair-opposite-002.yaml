# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [20.798, -3.845], peak: 0.513, decay: 0.153}
  - {position: [33.707, 3.792], peak: 3.922, decay: 0.259}
vehicle: {wheelbase_m: 2.83, max_lateral_accel_g: 0.37, speed_mps: 2.43, radius_m: 2.75, max_heading_deg: 30}
