# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [14.846, -1.099], peak: 3.717, decay: 0.096}
  - {position: [27.885, 2.645], peak: 3.636, decay: 0.185}
corridor: {left_m: 9.99, right_m: 5.19}
vehicle: {wheelbase_m: 3.07, max_lateral_accel_g: 0.28, speed_mps: 5.94, radius_m: 1.85, max_heading_deg: 60}
