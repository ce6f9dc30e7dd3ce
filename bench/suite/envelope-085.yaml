# riskpath suite scenario envelope-085 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (14.016465, -0.653443) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [14.016465, -0.653443]
    peak: 0.542023
    decay: 0.0136531
risk_distance: edge
vehicle:
  wheelbase_m: 2.786223
  max_lateral_accel_g: 0.444693
  speed_mps: 6.393979
  radius_m: 1.618035
  max_heading_deg: 44.553968
  curvature_model: paper
