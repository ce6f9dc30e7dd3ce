# riskpath suite scenario envelope-152 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (43.872647, -2.221523) m; the best-known value is in best_known.json.
frame: local
start: [-339.500325, -316.736785]
heading_deg: -139.662082
risks:
  - position: [-374.379796, -343.441969]
    peak: 0.424037
    decay: 0.3618639
risk_distance: edge
vehicle:
  wheelbase_m: 3.22346
  max_lateral_accel_g: 0.696684
  speed_mps: 13.666697
  radius_m: 3.894938
  max_heading_deg: 31.689787
  curvature_model: paper
