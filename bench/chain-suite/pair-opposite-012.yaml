# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [10.964, -3.981], peak: 1.285, decay: 0.044}
  - {position: [22.088, 3.201], peak: 4.368, decay: 0.249}
vehicle: {wheelbase_m: 2.95, max_lateral_accel_g: 0.52, speed_mps: 5.5, radius_m: 1.3, max_heading_deg: 60}
