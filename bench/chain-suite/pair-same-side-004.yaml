# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [14.955, 3.188], peak: 4.379, decay: 0.114}
  - {position: [34.565, 1.197], peak: 3.115, decay: 0.032}
vehicle: {wheelbase_m: 2.8, max_lateral_accel_g: 0.36, speed_mps: 3.42, radius_m: 1.6, max_heading_deg: 40}
