# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [19.459, 3.754], peak: 4.931, decay: 0.113}
  - {position: [41.65, -3.877], peak: 2.674, decay: 0.251}
vehicle: {wheelbase_m: 2.97, max_lateral_accel_g: 0.35, speed_mps: 2.05, radius_m: 2.7, max_heading_deg: 45}
