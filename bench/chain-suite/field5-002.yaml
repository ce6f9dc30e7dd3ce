# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.35, 4.478], peak: 3.06, decay: 0.253, radius_m: 3.15}
  - {position: [11.336, -2.808], peak: 2.347, decay: 0.178, radius_m: 2.79}
  - {position: [22.767, 5.689], peak: 4.134, decay: 0.021}
  - {position: [29.024, 2.154], peak: 3.909, decay: 0.171, radius_m: 3.34}
  - {position: [32.959, -0.936], peak: 1.258, decay: 0.044}
vehicle: {wheelbase_m: 2.83, max_lateral_accel_g: 0.4, speed_mps: 4.07, radius_m: 1.44, max_heading_deg: 50}
