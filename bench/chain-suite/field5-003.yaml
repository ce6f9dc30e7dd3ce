# chain suite: field5 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [16.02, -3.36], peak: 2.213, decay: 0.056, radius_m: 2.03}
  - {position: [28.819, 3.162], peak: 3.917, decay: 0.109, radius_m: 2.27}
  - {position: [33.532, -1.89], peak: 4.298, decay: 0.241}
  - {position: [38.436, 2.268], peak: 3.551, decay: 0.124, radius_m: 1.22}
  - {position: [48.594, -1.541], peak: 2.871, decay: 0.06}
vehicle: {wheelbase_m: 3.17, max_lateral_accel_g: 0.57, speed_mps: 3.66, radius_m: 1.72, max_heading_deg: 30}
