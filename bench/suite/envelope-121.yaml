# riskpath suite scenario envelope-121 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (56.38326, -8.503457) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [56.38326, -8.503457]
    peak: 5.265378
    decay: 0.0812305
risk_distance: edge
vehicle:
  wheelbase_m: 1.097903
  max_lateral_accel_g: 0.300756
  speed_mps: 12.748287
  radius_m: 0.894543
  max_heading_deg: 54.486846
  curvature_model: lateral_accel
