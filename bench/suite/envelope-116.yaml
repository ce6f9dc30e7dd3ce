# riskpath suite scenario envelope-116 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (19.300613, 9.097283) m; the best-known value is in best_known.json.
frame: local
start: [120.064436, -0.212456]
heading_deg: 120.767102
risks:
  - position: [102.374341, 11.717957]
    peak: 1.868623
    decay: 0.0219406
risk_distance: edge
vehicle:
  wheelbase_m: 1.523638
  max_lateral_accel_g: 0.252141
  speed_mps: 9.625745
  radius_m: 3.776762
  max_heading_deg: 33.317064
  curvature_model: lateral_accel
