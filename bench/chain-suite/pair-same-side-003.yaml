# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [15.284, -2.521], peak: 4.193, decay: 0.111}
  - {position: [34.349, -3.144], peak: 2.199, decay: 0.062}
vehicle: {wheelbase_m: 3.43, max_lateral_accel_g: 0.32, speed_mps: 4.45, radius_m: 2.31, max_heading_deg: 40}
