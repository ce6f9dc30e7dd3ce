# riskpath suite scenario envelope-097 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (18.135397, 10.740117) m; the best-known value is in best_known.json.
frame: local
start: [-231.757221, -143.560427]
heading_deg: 35.883424
risks:
  - position: [-223.358909, -124.228819]
    peak: 0.218862
    decay: 0.0107621
risk_distance: edge
vehicle:
  wheelbase_m: 2.450615
  max_lateral_accel_g: 0.386476
  speed_mps: 4.614879
  radius_m: 3.167809
  max_heading_deg: 36.118257
  curvature_model: lateral_accel
