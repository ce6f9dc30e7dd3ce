# riskpath suite scenario envelope-148 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (60.849643, 6.985132) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [60.849643, 6.985132]
    peak: 0.124812
    decay: 0.1944013
risk_distance: center
vehicle:
  wheelbase_m: 3.821047
  max_lateral_accel_g: 0.452769
  speed_mps: 13.083153
  radius_m: 0.607282
  max_heading_deg: 32.342992
  curvature_model: lateral_accel
