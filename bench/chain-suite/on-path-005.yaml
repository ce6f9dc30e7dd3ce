# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [39.979, 0.877], peak: 3.727, decay: 0.205}
  - {position: [42.778, 0.154], peak: 2.037, decay: 0.146}
vehicle: {wheelbase_m: 2.75, max_lateral_accel_g: 0.28, speed_mps: 4.3, radius_m: 2.61, max_heading_deg: 50}
