# chain suite: field10 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [13.755, -6.287], peak: 4.054, decay: 0.036}
  - {position: [16.01, 5.662], peak: 4.574, decay: 0.094, radius_m: 1.98}
  - {position: [19.385, -6.088], peak: 1.722, decay: 0.199}
  - {position: [33.814, -1.614], peak: 4.449, decay: 0.197}
  - {position: [35.261, 5.755], peak: 3.423, decay: 0.026}
  - {position: [39.274, 3.792], peak: 1.774, decay: 0.177}
  - {position: [49.655, -0.972], peak: 4.89, decay: 0.28}
  - {position: [54.855, -1.126], peak: 2.819, decay: 0.166}
  - {position: [73.555, 0.605], peak: 2.846, decay: 0.059}
  - {position: [79.166, -7.958], peak: 0.889, decay: 0.043}
vehicle: {wheelbase_m: 3.25, max_lateral_accel_g: 0.38, speed_mps: 4.42, radius_m: 2.31, max_heading_deg: 40}
