# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [14.803, -1.613], peak: 4.003, decay: 0.295}
  - {position: [32.874, 0.898], peak: 3.686, decay: 0.147}
vehicle: {wheelbase_m: 2.83, max_lateral_accel_g: 0.26, speed_mps: 5.71, radius_m: 2.22, max_heading_deg: 30}
