# riskpath suite scenario envelope-079 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (25.337182, 0.063745) m; the best-known value is in best_known.json.
frame: local
start: [-393.131004, 69.514057]
heading_deg: -28.122189
risks:
  - position: [-370.754972, 57.627508]
    peak: 1.860626
    decay: 0.0699553
risk_distance: edge
vehicle:
  wheelbase_m: 2.06
  max_lateral_accel_g: 0.371684
  speed_mps: 2.017536
  radius_m: 2.124891
  max_heading_deg: 26.306828
  curvature_model: lateral_accel
