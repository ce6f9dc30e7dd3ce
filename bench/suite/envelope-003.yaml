# riskpath suite scenario envelope-003 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (66.608154, -9.293767) m; the best-known value is in best_known.json.
frame: local
start: [-419.758846, 110.651881]
heading_deg: -111.327263
risks:
  - position: [-452.64118, 51.98526]
    peak: 0.173427
    decay: 0.2656914
risk_distance: edge
vehicle:
  wheelbase_m: 3.689437
  max_lateral_accel_g: 0.282672
  speed_mps: 5.631644
  radius_m: 1.503677
  max_heading_deg: 50.918
  curvature_model: lateral_accel
