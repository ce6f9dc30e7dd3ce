# riskpath suite scenario envelope-019 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (13.351655, -4.562723) m; the best-known value is in best_known.json.
frame: local
start: [-199.542755, 48.432515]
heading_deg: 40.982526
risks:
  - position: [-186.471097, 53.744471]
    peak: 2.07177
    decay: 0.0407588
risk_distance: edge
vehicle:
  wheelbase_m: 3.383397
  max_lateral_accel_g: 0.606651
  speed_mps: 6.734514
  radius_m: 2.278869
  max_heading_deg: 30.408841
  curvature_model: lateral_accel
