# riskpath suite scenario speed-010 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (43.270723, -2.88206) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [43.270723, -2.88206]
    peak: 0.161669
    decay: 0.2883588
risk_distance: edge
vehicle:
  wheelbase_m: 3.643864
  max_lateral_accel_g: 0.5582
  speed_mps: 14.173693
  radius_m: 1.783671
  max_heading_deg: 21.608109
  curvature_model: lateral_accel
