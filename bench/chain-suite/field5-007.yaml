# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [9.485, 3.578], peak: 0.879, decay: 0.087}
  - {position: [20.133, -4.197], peak: 3.0, decay: 0.187}
  - {position: [26.792, 5.368], peak: 1.352, decay: 0.134}
  - {position: [34.761, -0.066], peak: 2.016, decay: 0.266}
  - {position: [46.741, 5.553], peak: 2.647, decay: 0.204}
vehicle: {wheelbase_m: 3.0, max_lateral_accel_g: 0.35, speed_mps: 3.17, radius_m: 1.5, max_heading_deg: 60}
