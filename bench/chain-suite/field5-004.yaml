# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [9.607, -2.995], peak: 3.624, decay: 0.178, radius_m: 1.97}
  - {position: [10.163, 4.926], peak: 4.126, decay: 0.278}
  - {position: [48.729, -1.871], peak: 4.065, decay: 0.045}
  - {position: [49.967, -0.442], peak: 0.786, decay: 0.168, radius_m: 2.25}
  - {position: [51.545, -0.514], peak: 0.698, decay: 0.225, radius_m: 2.68}
vehicle: {wheelbase_m: 2.98, max_lateral_accel_g: 0.52, speed_mps: 5.63, radius_m: 1.88, max_heading_deg: 45}
