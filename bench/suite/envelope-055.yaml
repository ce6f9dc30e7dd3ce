# riskpath suite scenario envelope-055 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (74.570501, -6.19293) m; the best-known value is in best_known.json.
frame: local
start: [-120.551147, 435.138406]
heading_deg: -100.545603
risks:
  - position: [-140.287224, 362.960852]
    peak: 0.136229
    decay: 0.0109527
risk_distance: edge
vehicle:
  wheelbase_m: 2.637725
  max_lateral_accel_g: 0.431784
  speed_mps: 4.196837
  radius_m: 2.366323
  max_heading_deg: 57.738542
  curvature_model: lateral_accel
