# riskpath suite scenario envelope-112 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (54.514701, -7.42575) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [54.514701, -7.42575]
    peak: 0.138166
    decay: 0.4266639
risk_distance: edge
vehicle:
  wheelbase_m: 3.323495
  max_lateral_accel_g: 0.496003
  speed_mps: 6.564053
  radius_m: 3.70435
  max_heading_deg: 38.91221
  curvature_model: lateral_accel
