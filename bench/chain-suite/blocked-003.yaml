# chain suite: blocked (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [16.501, 0.0], peak: 2.827, decay: 0.21}
  - {position: [27.92, 1.815], peak: 2.36, decay: 0.273}
corridor: {left_m: 2.1, right_m: 2.24}
vehicle: {wheelbase_m: 3.35, max_lateral_accel_g: 0.41, speed_mps: 6.48, radius_m: 2.61, max_heading_deg: 45}
