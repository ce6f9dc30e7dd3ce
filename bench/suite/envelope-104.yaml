# riskpath suite scenario envelope-104 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (31.021947, 2.167949) m; the best-known value is in best_known.json.
frame: local
start: [-391.549195, -34.902011]
heading_deg: 110.925059
risks:
  - position: [-404.653546, -6.700288]
    peak: 3.637091
    decay: 0.0560606
risk_distance: edge
vehicle:
  wheelbase_m: 3.281719
  max_lateral_accel_g: 0.770839
  speed_mps: 11.712247
  radius_m: 1.207985
  max_heading_deg: 32.088848
  curvature_model: lateral_accel
