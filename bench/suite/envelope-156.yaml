# riskpath suite scenario envelope-156 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (63.817072, 7.146026) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [63.817072, 7.146026]
    peak: 0.853046
    decay: 0.12739
risk_distance: edge
vehicle:
  wheelbase_m: 1.81638
  max_lateral_accel_g: 0.665574
  speed_mps: 6.924656
  radius_m: 3.761965
  max_heading_deg: 21.975264
  curvature_model: lateral_accel
