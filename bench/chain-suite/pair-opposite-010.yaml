# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [13.561, 0.232], peak: 4.46, decay: 0.029}
  - {position: [37.015, -3.823], peak: 3.077, decay: 0.17}
vehicle: {wheelbase_m: 2.68, max_lateral_accel_g: 0.52, speed_mps: 2.1, radius_m: 1.46, max_heading_deg: 60}
