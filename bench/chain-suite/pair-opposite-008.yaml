# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.872, 1.862], peak: 1.917, decay: 0.198}
  - {position: [31.895, -0.576], peak: 1.066, decay: 0.136}
vehicle: {wheelbase_m: 2.54, max_lateral_accel_g: 0.42, speed_mps: 6.88, radius_m: 2.43, max_heading_deg: 50}
