start: [+1e-300, -0]
risks: [{position: [1e6, 1e-308], peak: 1e-300, decay: 1e-300}]
vehicle: {wheelbase_m: 1e-300, max_lateral_accel_g: 1e300, gravity_mps2: 1e-300, speed_mps: 1e300, radius_m: 1e-300, max_curvature: 1e300}
optimizer: {algorithm: iga, population: 100000, generations: 1000000, elite_fraction: 0.5, roulette_fraction: 0.5, mutation_rate: 1, stall_generations: 0, stop_after_stall: 1000000, seed: 18446744073709551615}
