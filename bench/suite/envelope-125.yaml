# riskpath suite scenario envelope-125 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (49.476596, 7.895573) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [49.476596, 7.895573]
    peak: 4.848406
    decay: 0.130188
risk_distance: edge
vehicle:
  wheelbase_m: 3.692089
  max_lateral_accel_g: 0.594537
  speed_mps: 13.591169
  radius_m: 3.851994
  max_heading_deg: 25.121041
  curvature_model: lateral_accel
