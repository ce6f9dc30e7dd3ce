start: [0, 0]
heading_deg: 270
risks: [{position: [0, -12], peak: 2.5, decay: 0.5}]
risk_distance: center
corridor: {left_m: 0, right_m: 6}
vehicle: {wheelbase_m: 2.5, max_lateral_accel_mps2: 3, speed_mps: 6, radius_m: 1.5, max_heading_deg: 89.9, max_steer_deg: 0.5, curvature_model: lateral_accel}
optimizer: {algorithm: fast, samples: 8, starts: 1, local_evaluations: 6, local_step_share: 1e-300, polish_evaluations: 0, escalation_evaluations: 0, time_budget_ms: 0.001, seed: 0}
