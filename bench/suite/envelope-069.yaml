# riskpath suite scenario envelope-069 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (7.26994, -1.466864) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [7.26994, -1.466864]
    peak: 7.379121
    decay: 0.1060687
risk_distance: edge
vehicle:
  wheelbase_m: 2.102528
  max_lateral_accel_g: 0.221375
  speed_mps: 6.055551
  radius_m: 1.562006
  max_heading_deg: 46.165543
  curvature_model: lateral_accel
