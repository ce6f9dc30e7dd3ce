# riskpath suite scenario abeam-013 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (9.624517, -5.763517) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [9.624517, -5.763517]
    peak: 0.165215
    decay: 0.0359296
risk_distance: center
vehicle:
  wheelbase_m: 2.219105
  max_lateral_accel_g: 0.344552
  speed_mps: 14.01
  radius_m: 2.378122
  max_heading_deg: 40.265368
  curvature_model: paper
