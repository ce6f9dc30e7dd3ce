# chain suite: blocked (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [16.521, 0.0], peak: 2.073, decay: 0.239}
  - {position: [36.317, -1.952], peak: 3.266, decay: 0.128}
corridor: {left_m: 1.16, right_m: 1.16}
vehicle: {wheelbase_m: 2.75, max_lateral_accel_g: 0.6, speed_mps: 7.66, radius_m: 1.59, max_heading_deg: 50}
