# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [13.728, 2.538], peak: 4.098, decay: 0.074}
  - {position: [30.866, 2.229], peak: 3.787, decay: 0.254}
  - {position: [30.981, -1.039], peak: 2.644, decay: 0.16}
  - {position: [36.074, -4.298], peak: 3.834, decay: 0.219}
  - {position: [45.525, -1.279], peak: 3.059, decay: 0.222}
vehicle: {wheelbase_m: 2.59, max_lateral_accel_g: 0.36, speed_mps: 7.19, radius_m: 1.65, max_heading_deg: 30}
