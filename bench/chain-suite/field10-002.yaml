# chain suite: field10 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [10.236, -4.753], peak: 2.395, decay: 0.128, radius_m: 3.81}
  - {position: [22.08, 2.786], peak: 4.839, decay: 0.058}
  - {position: [29.645, 4.48], peak: 0.798, decay: 0.107}
  - {position: [36.883, 5.587], peak: 4.642, decay: 0.099}
  - {position: [42.703, 6.909], peak: 2.475, decay: 0.071}
  - {position: [57.15, -2.762], peak: 3.267, decay: 0.286, radius_m: 3.93}
  - {position: [57.774, 4.213], peak: 3.707, decay: 0.277, radius_m: 2.52}
  - {position: [66.091, -4.703], peak: 4.071, decay: 0.276}
  - {position: [70.274, -2.926], peak: 4.533, decay: 0.08}
  - {position: [81.159, -7.723], peak: 0.721, decay: 0.117, radius_m: 1.4}
vehicle: {wheelbase_m: 2.73, max_lateral_accel_g: 0.31, speed_mps: 5.28, radius_m: 2.2, max_heading_deg: 50}
