# riskpath suite scenario abeam-015 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (9.501627, -10.172553) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.501627, -10.172553]
    peak: 0.14518
    decay: 0.083092
risk_distance: edge
corridor: {left_m: 13.670035, right_m: 27.122972}
vehicle:
  wheelbase_m: 1.772192
  max_lateral_accel_g: 0.258878
  speed_mps: 9.642358
  radius_m: 1.1992
  max_heading_deg: 22.183159
  curvature_model: lateral_accel
