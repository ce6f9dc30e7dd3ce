# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [24.794, 2.864], peak: 2.348, decay: 0.047}
  - {position: [35.434, 0.731], peak: 1.347, decay: 0.296}
vehicle: {wheelbase_m: 2.67, max_lateral_accel_g: 0.6, speed_mps: 2.05, radius_m: 1.94, max_heading_deg: 30}
