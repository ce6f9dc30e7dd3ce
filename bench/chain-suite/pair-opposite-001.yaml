# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [21.883, -1.365], peak: 1.349, decay: 0.291}
  - {position: [37.589, 3.829], peak: 4.172, decay: 0.282}
vehicle: {wheelbase_m: 3.36, max_lateral_accel_g: 0.36, speed_mps: 3.46, radius_m: 2.91, max_heading_deg: 40}
