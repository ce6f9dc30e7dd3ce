# chain suite: corridor (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [12.715, 2.621], peak: 0.588, decay: 0.123}
  - {position: [26.101, -1.392], peak: 1.77, decay: 0.158}
corridor: {left_m: 4.91, right_m: 4.53}
vehicle: {wheelbase_m: 2.71, max_lateral_accel_g: 0.44, speed_mps: 6.48, radius_m: 1.09, max_heading_deg: 50}
