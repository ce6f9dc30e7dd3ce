# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [12.719, 1.613], peak: 4.73, decay: 0.101}
  - {position: [25.497, -3.777], peak: 4.843, decay: 0.11}
vehicle: {wheelbase_m: 3.36, max_lateral_accel_g: 0.35, speed_mps: 6.03, radius_m: 1.21, max_heading_deg: 60}
