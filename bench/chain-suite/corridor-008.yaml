# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.195, -0.434], peak: 4.158, decay: 0.251}
  - {position: [27.578, -1.497], peak: 2.322, decay: 0.284}
corridor: {left_m: 10.63, right_m: 9.2}
vehicle: {wheelbase_m: 3.44, max_lateral_accel_g: 0.3, speed_mps: 5.68, radius_m: 1.36, max_heading_deg: 50}
