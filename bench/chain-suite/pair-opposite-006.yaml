# chain suite: pair-opposite (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [10.034, -1.315], peak: 1.23, decay: 0.136}
  - {position: [30.373, 0.036], peak: 2.309, decay: 0.176}
vehicle: {wheelbase_m: 3.32, max_lateral_accel_g: 0.27, speed_mps: 5.79, radius_m: 1.46, max_heading_deg: 30}
