# riskpath suite scenario envelope-117 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (17.805262, -7.419698) m; the best-known value is in best_known.json.
frame: local
start: [66.080552, -493.680974]
heading_deg: 79.432207
risks:
  - position: [76.639865, -477.538478]
    peak: 0.157393
    decay: 0.2112064
risk_distance: edge
corridor: {left_m: 1.753054, right_m: 0.319976}
vehicle:
  wheelbase_m: 2.274901
  max_lateral_accel_g: 0.144617
  speed_mps: 6.297765
  radius_m: 1.622563
  max_heading_deg: 35.50918
  curvature_model: lateral_accel
