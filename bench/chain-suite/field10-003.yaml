# chain suite: field10 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [8.731, 0.8], peak: 2.857, decay: 0.047}
  - {position: [12.626, 6.309], peak: 4.218, decay: 0.196}
  - {position: [13.375, 1.265], peak: 0.836, decay: 0.238}
  - {position: [18.451, 0.262], peak: 3.457, decay: 0.104}
  - {position: [18.777, -1.723], peak: 1.399, decay: 0.102}
  - {position: [43.446, -1.214], peak: 0.544, decay: 0.139, radius_m: 3.56}
  - {position: [62.205, 0.676], peak: 0.79, decay: 0.281}
  - {position: [77.766, -1.822], peak: 4.048, decay: 0.226, radius_m: 3.54}
  - {position: [86.198, 4.067], peak: 2.079, decay: 0.137, radius_m: 2.24}
  - {position: [88.804, 4.128], peak: 4.84, decay: 0.057}
vehicle: {wheelbase_m: 3.01, max_lateral_accel_g: 0.57, speed_mps: 7.12, radius_m: 2.75, max_heading_deg: 50}
