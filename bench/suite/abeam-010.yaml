# riskpath suite scenario abeam-010 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (32.285572, -9.531073) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [32.285572, -9.531073]
    peak: 5.432969
    decay: 0.4841658
risk_distance: edge
vehicle:
  wheelbase_m: 2.78087
  max_lateral_accel_g: 0.27117
  speed_mps: 12.068441
  radius_m: 1.144357
  max_heading_deg: 23.45099
  curvature_model: lateral_accel
