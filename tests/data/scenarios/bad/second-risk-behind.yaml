start: [0, 0]
risks:
  - {position: [10, 0], peak: 1, decay: 0.02}
  - {position: [-5, 3], peak: 1, decay: 0.02}
vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7}
