# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [21.755, -0.953], peak: 2.513, decay: 0.253}
  - {position: [32.388, 2.487], peak: 1.636, decay: 0.048}
vehicle: {wheelbase_m: 2.99, max_lateral_accel_g: 0.29, speed_mps: 5.39, radius_m: 1.41, max_heading_deg: 40}
