# riskpath suite scenario sliver-speed-013 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.789 x the reach bound's edge 8.172 m/s. Path frame: risk at (17.134147, 0) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [17.134147, 0]
    peak: 4.098809
    decay: 0.0374112
risk_distance: edge
vehicle:
  wheelbase_m: 3.12738
  max_lateral_accel_g: 0.210638
  speed_mps: 6.447205
  radius_m: 2.318845
  max_heading_deg: 52.934189
  curvature_model: paper
