# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [21.06, 2.962], peak: 4.56, decay: 0.282, radius_m: 1.95}
  - {position: [24.862, -0.231], peak: 1.898, decay: 0.207, radius_m: 1.8}
  - {position: [26.215, 1.566], peak: 1.009, decay: 0.256, radius_m: 2.82}
  - {position: [36.586, 1.479], peak: 3.261, decay: 0.163, radius_m: 1.95}
  - {position: [46.351, 2.842], peak: 4.494, decay: 0.168, radius_m: 1.82}
vehicle: {wheelbase_m: 3.06, max_lateral_accel_g: 0.47, speed_mps: 4.82, radius_m: 1.61, max_heading_deg: 40}
