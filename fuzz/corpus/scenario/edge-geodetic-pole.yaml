frame: geodetic
start: {lon_deg: "179°59'59.999\"E", lat_deg: 89.9999999}
heading_deg: -720.5
risks: [{position: {lon_deg: -179.9999, lat_deg: "89d59m59.99sN"}, peak: 1, decay: 0.02}]
vehicle: {wheelbase_m: 3, max_lateral_accel_g: 0.4, speed_mps: 4, radius_m: 2.7, curvature_model: paper}
