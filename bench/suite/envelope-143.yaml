# riskpath suite scenario envelope-143 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (30.366535, 0.061805) m; the best-known value is in best_known.json.
frame: local
start: [139.192837, 213.142321]
heading_deg: -162.447434
risks:
  - position: [110.258787, 203.925434]
    peak: 0.116512
    decay: 0.2082954
risk_distance: edge
corridor: {left_m: 3.525446, right_m: 1.200104}
vehicle:
  wheelbase_m: 3.298219
  max_lateral_accel_g: 0.462361
  speed_mps: 10.119767
  radius_m: 2.335839
  max_heading_deg: 31.631615
  curvature_model: lateral_accel
