# chain suite: blocked (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [16.923, 0.0], peak: 3.398, decay: 0.279}
  - {position: [33.052, 0.454], peak: 4.021, decay: 0.096}
corridor: {left_m: 1.5, right_m: 1.1}
vehicle: {wheelbase_m: 3.11, max_lateral_accel_g: 0.47, speed_mps: 4.39, radius_m: 2.16, max_heading_deg: 45}
