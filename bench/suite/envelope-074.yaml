# riskpath suite scenario envelope-074 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (30.299615, 8.752217) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [30.299615, 8.752217]
    peak: 0.577751
    decay: 0.0300896
risk_distance: edge
vehicle:
  wheelbase_m: 3.038329
  max_lateral_accel_g: 0.358567
  speed_mps: 8.261874
  radius_m: 1.815528
  max_heading_deg: 37.160884
  curvature_model: paper
