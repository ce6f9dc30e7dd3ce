# chain suite: on-path (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [26.548, -0.141], peak: 1.442, decay: 0.172}
  - {position: [41.665, 0.764], peak: 2.816, decay: 0.277, radius_m: 3.39}
vehicle: {wheelbase_m: 2.63, max_lateral_accel_g: 0.43, speed_mps: 4.41, radius_m: 1.13, max_heading_deg: 50}
