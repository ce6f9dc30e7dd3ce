# riskpath suite scenario envelope-118 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.464987, 7.601461) m; the best-known value is in best_known.json.
frame: local
start: [-136.332335, 373.047036]
heading_deg: 175.290251
risks:
  - position: [-176.288208, 368.711636]
    peak: 7.604066
    decay: 0.4539856
risk_distance: edge
vehicle:
  wheelbase_m: 3.879972
  max_lateral_accel_g: 0.559905
  speed_mps: 7.590223
  radius_m: 2.652908
  max_heading_deg: 23.861495
  curvature_model: lateral_accel
