# riskpath suite scenario abeam-017 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (3.529249, 5.146547) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.529249, 5.146547]
    peak: 3.285153
    decay: 0.0074886
risk_distance: edge
vehicle:
  wheelbase_m: 2.355842
  max_lateral_accel_g: 0.544847
  speed_mps: 10.041854
  radius_m: 3.55391
  max_heading_deg: 40.492683
  curvature_model: lateral_accel
