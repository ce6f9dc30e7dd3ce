# riskpath suite scenario envelope-141 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (67.502499, -6.155953) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [67.502499, -6.155953]
    peak: 1.225459
    decay: 0.0326899
risk_distance: edge
vehicle:
  wheelbase_m: 2.668016
  max_lateral_accel_g: 0.48113
  speed_mps: 14.446415
  radius_m: 2.336187
  max_heading_deg: 41.797082
  curvature_model: lateral_accel
