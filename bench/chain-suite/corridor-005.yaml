# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.229, 1.728], peak: 0.925, decay: 0.025}
  - {position: [9.106, 0.25], peak: 1.858, decay: 0.284}
  - {position: [24.006, 1.258], peak: 3.879, decay: 0.24}
corridor: {left_m: 9.25, right_m: 5.36}
vehicle: {wheelbase_m: 3.32, max_lateral_accel_g: 0.57, speed_mps: 4.0, radius_m: 2.73, max_heading_deg: 30}
