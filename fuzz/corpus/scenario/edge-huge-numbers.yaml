start: [1.7976931348623157e308, -1.7976931348623157e308]
heading_deg: 1e308
risks: [{position: [8.98e307, 8.98e307], peak: 1e308, decay: 1e308}]
vehicle: {wheelbase_m: 1e308, max_lateral_accel_mps2: 1e308, speed_mps: 1e-308, radius_m: 1e308, max_heading_deg: 1e-308}
