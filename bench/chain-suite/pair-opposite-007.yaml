# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [13.819, 1.018], peak: 2.537, decay: 0.144}
  - {position: [32.461, -1.733], peak: 3.825, decay: 0.162}
vehicle: {wheelbase_m: 3.32, max_lateral_accel_g: 0.55, speed_mps: 6.74, radius_m: 2.96, max_heading_deg: 60}
