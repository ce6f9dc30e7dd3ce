# riskpath suite scenario envelope-091 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (4.538175, -4.839409) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [4.538175, -4.839409]
    peak: 1.082898
    decay: 0.0461776
risk_distance: edge
vehicle:
  wheelbase_m: 3.512159
  max_lateral_accel_g: 0.174085
  speed_mps: 7.572693
  radius_m: 1.423665
  max_heading_deg: 50.705598
  curvature_model: lateral_accel
