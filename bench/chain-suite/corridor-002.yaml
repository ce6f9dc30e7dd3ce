# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [25.784, -0.196], peak: 1.168, decay: 0.218}
  - {position: [33.406, 2.19], peak: 1.42, decay: 0.203}
corridor: {left_m: 6.72, right_m: 7.0}
vehicle: {wheelbase_m: 2.64, max_lateral_accel_g: 0.29, speed_mps: 7.25, radius_m: 1.95, max_heading_deg: 40}
