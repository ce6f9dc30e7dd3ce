# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [10.16, 4.28], peak: 3.683, decay: 0.181}
  - {position: [16.385, -1.578], peak: 3.714, decay: 0.042}
  - {position: [39.676, -0.695], peak: 2.993, decay: 0.258}
  - {position: [48.308, 5.662], peak: 4.747, decay: 0.034, radius_m: 3.87}
  - {position: [57.149, 0.437], peak: 3.278, decay: 0.2}
vehicle: {wheelbase_m: 3.05, max_lateral_accel_g: 0.26, speed_mps: 3.38, radius_m: 1.08, max_heading_deg: 45}
