# riskpath suite scenario speed-002 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (30.819908, -2.103008) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [30.819908, -2.103008]
    peak: 2.429466
    decay: 0.2069002
risk_distance: edge
vehicle:
  wheelbase_m: 2.461071
  max_lateral_accel_g: 0.580773
  speed_mps: 14.469522
  radius_m: 1.30533
  max_heading_deg: 47.040144
  curvature_model: paper
