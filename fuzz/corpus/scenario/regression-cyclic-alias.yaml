start: &a [0, 0ition: *a, ]
risks: [{position: *a, peak: 1, decay: 0.02}]
vehicle: {<<: {wheelbase_m: 3}, max_lateral_accel_g: 0.4, nuled_mps: 4, radius_m: 2.7}
? [complex, key]
: 1
