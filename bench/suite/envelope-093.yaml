# riskpath suite scenario envelope-093 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (51.663113, 1.817831) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [51.663113, 1.817831]
    peak: 0.101107
    decay: 0.0331311
risk_distance: edge
vehicle:
  wheelbase_m: 3.893558
  max_lateral_accel_g: 0.226589
  speed_mps: 10.695689
  radius_m: 2.777854
  max_heading_deg: 30.065786
  curvature_model: paper
