# chain suite: field10 (scripts/make-chain-suite)
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - {position: [11.544, -4.191], peak: 2.155, decay: 0.167}
  - {position: [12.998, -0.504], peak: 1.946, decay: 0.065, radius_m: 1.48}
  - {position: [23.586, 4.317], peak: 2.889, decay: 0.193}
  - {position: [33.419, 7.816], peak: 0.935, decay: 0.249, radius_m: 1.97}
  - {position: [45.377, -4.671], peak: 1.057, decay: 0.082}
  - {position: [56.255, -6.46], peak: 1.898, decay: 0.127}
  - {position: [64.811, 1.177], peak: 1.074, decay: 0.154, radius_m: 1.83}
  - {position: [71.424, -5.404], peak: 1.678, decay: 0.248}
  - {position: [77.911, 4.013], peak: 3.758, decay: 0.208}
  - {position: [79.527, -6.262], peak: 2.993, decay: 0.189}
vehicle: {wheelbase_m: 3.35, max_lateral_accel_g: 0.26, speed_mps: 5.13, radius_m: 1.84, max_heading_deg: 45}
