# riskpath suite scenario envelope-045 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (66.219088, -8.944356) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [66.219088, -8.944356]
    peak: 1.606581
    decay: 0.260022
risk_distance: center
vehicle:
  wheelbase_m: 1.975684
  max_lateral_accel_g: 0.592259
  speed_mps: 14.199576
  radius_m: 3.95098
  max_heading_deg: 26.536606
  curvature_model: paper
