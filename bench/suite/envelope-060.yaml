# riskpath suite scenario envelope-060 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (71.650631, -9.209254) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [71.650631, -9.209254]
    peak: 5.394647
    decay: 0.0094115
risk_distance: center
vehicle:
  wheelbase_m: 2.90552
  max_lateral_accel_g: 0.141093
  speed_mps: 1.497871
  radius_m: 3.157534
  max_heading_deg: 38.932786
  curvature_model: paper
