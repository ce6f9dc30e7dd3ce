# riskpath suite scenario envelope-151 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.564571, 9.185113) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [39.564571, 9.185113]
    peak: 1.123006
    decay: 0.0569741
risk_distance: edge
vehicle:
  wheelbase_m: 2.805197
  max_lateral_accel_g: 0.744362
  speed_mps: 3.067105
  radius_m: 0.926706
  max_heading_deg: 58.274163
  curvature_model: lateral_accel
