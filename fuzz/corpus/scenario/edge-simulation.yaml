start: [0, 0]
risks: [{position: [20, 1], peak: 1, decay: 0.02}]
vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7}
sensor: {range_m: 15, noise_m: 0.3, seed: 7}
risk_updates: [{t_s: 0, position: [20, 1]}, {t_s: 0, position: [21, -1]}, {t_s: 1e300, position: [22, 0]}]
simulation: {dt_s: 0.01, duration_s: 30, tracker: pure_pursuit, lookahead_m: 3, max_steer_rate_deg_s: 60, replan_heading_deg: 0}
