# chain suite: pair-same-side (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [20.019, -1.411], peak: 3.188, decay: 0.041}
  - {position: [34.371, -2.71], peak: 3.017, decay: 0.295}
vehicle: {wheelbase_m: 3.16, max_lateral_accel_g: 0.33, speed_mps: 7.32, radius_m: 1.65, max_heading_deg: 45}
