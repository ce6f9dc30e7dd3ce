# riskpath suite scenario envelope-164 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (44.295165, -2.00193) m; the best-known value is in best_known.json.
frame: local
start: [-23.75452, -318.577421]
heading_deg: -74.227136
risks:
  - position: [-13.64056, -361.748906]
    peak: 0.157061
    decay: 0.074921
risk_distance: edge
corridor: {left_m: 0, right_m: 5.299632}
vehicle:
  wheelbase_m: 1.39237
  max_lateral_accel_g: 0.125124
  speed_mps: 10.292634
  radius_m: 2.676708
  max_heading_deg: 28.684814
  curvature_model: paper
