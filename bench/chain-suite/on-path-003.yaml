# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [9.113, 0.078], peak: 3.852, decay: 0.208, radius_m: 2.14}
  - {position: [27.255, 0.832], peak: 4.423, decay: 0.154, radius_m: 3.41}
vehicle: {wheelbase_m: 3.11, max_lateral_accel_g: 0.37, speed_mps: 7.63, radius_m: 1.72, max_heading_deg: 30}
