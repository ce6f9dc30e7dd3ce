# riskpath suite scenario abeam-014 (category abeam; scripts/make-suite --seed 20250126)
# risk far off the path. Path frame: risk at (24.377759, 10.719389) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [24.377759, 10.719389]
    peak: 1.010411
    decay: 0.1398925
risk_distance: edge
vehicle:
  wheelbase_m: 1.290724
  max_lateral_accel_g: 0.315058
  speed_mps: 9.126347
  radius_m: 0.981843
  max_heading_deg: 52.797941
  curvature_model: lateral_accel
