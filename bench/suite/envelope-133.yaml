# riskpath suite scenario envelope-133 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (19.849637, 7.590857) m; the best-known value is in best_known.json.
frame: local
start: [77.181776, -431.84115]
heading_deg: -69.532322
risks:
  - position: [91.234419, -447.783308]
    peak: 1.038461
    decay: 0.1193427
risk_distance: edge
vehicle:
  wheelbase_m: 3.747983
  max_lateral_accel_g: 0.200822
  speed_mps: 1.097477
  radius_m: 2.149419
  max_heading_deg: 28.080426
  curvature_model: lateral_accel
