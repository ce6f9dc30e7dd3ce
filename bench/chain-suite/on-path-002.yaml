# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.685, -0.714], peak: 2.104, decay: 0.124}
  - {position: [47.871, -0.852], peak: 0.551, decay: 0.03}
vehicle: {wheelbase_m: 2.69, max_lateral_accel_g: 0.58, speed_mps: 7.68, radius_m: 1.34, max_heading_deg: 60}
