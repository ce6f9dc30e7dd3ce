# riskpath suite scenario envelope-034 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (36.985978, -11.291912) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [36.985978, -11.291912]
    peak: 0.549717
    decay: 0.007834
risk_distance: edge
vehicle:
  wheelbase_m: 2.323198
  max_lateral_accel_g: 0.734694
  speed_mps: 6.201895
  radius_m: 1.717494
  max_heading_deg: 53.515868
  curvature_model: paper
