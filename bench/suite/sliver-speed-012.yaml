# riskpath suite scenario sliver-speed-012 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.916 x the reach bound's edge 3.839 m/s. Path frame: risk at (5.870871, 0.399397) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.870871, 0.399397]
    peak: 0.705879
    decay: 0.0867639
risk_distance: edge
vehicle:
  wheelbase_m: 2.374115
  max_lateral_accel_g: 0.488874
  speed_mps: 3.516633
  radius_m: 3.963496
  max_heading_deg: 49.683415
  curvature_model: lateral_accel
