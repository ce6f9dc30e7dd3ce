# riskpath suite scenario sliver-speed-002 (category sliver-speed; scripts/make-suite --seed 20250126)
# thin sliver: speed 0.585 x the reach bound's edge 13.035 m/s. Path frame: risk at (9.779026, -0.083317) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.779026, -0.083317]
    peak: 2.826948
    decay: 0.1603679
risk_distance: edge
vehicle:
  wheelbase_m: 1.02648
  max_lateral_accel_g: 0.466286
  speed_mps: 7.6189
  radius_m: 0.729575
  max_heading_deg: 46.920906
  curvature_model: lateral_accel
