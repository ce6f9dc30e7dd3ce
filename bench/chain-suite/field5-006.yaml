# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [28.305, -2.305], peak: 0.925, decay: 0.19}
  - {position: [28.737, 4.72], peak: 1.668, decay: 0.053}
  - {position: [29.914, 2.601], peak: 3.628, decay: 0.191, radius_m: 3.16}
  - {position: [30.294, -3.683], peak: 2.724, decay: 0.108}
  - {position: [47.771, -2.78], peak: 3.094, decay: 0.052, radius_m: 1.46}
vehicle: {wheelbase_m: 3.21, max_lateral_accel_g: 0.36, speed_mps: 7.6, radius_m: 2.53, max_heading_deg: 60}
