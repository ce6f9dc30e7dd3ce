# riskpath suite scenario envelope-140 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (25.482454, 2.769672) m; the best-known value is in best_known.json.
frame: local
start: [-321.159456, 115.188936]
heading_deg: -109.009206
risks:
  - position: [-326.840972, 90.193998]
    peak: 2.155667
    decay: 0.1099023
risk_distance: edge
vehicle:
  wheelbase_m: 3.538759
  max_lateral_accel_g: 0.225571
  speed_mps: 10.862244
  radius_m: 2.776745
  max_heading_deg: 39.224439
  curvature_model: paper
