# riskpath suite scenario abeam-005 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (3.027507, -8.033162) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [3.027507, -8.033162]
    peak: 6.203663
    decay: 0.2290641
risk_distance: edge
corridor: {left_m: 23.59453, right_m: 19.895912}
vehicle:
  wheelbase_m: 1.499384
  max_lateral_accel_g: 0.131554
  speed_mps: 8.732755
  radius_m: 3.432221
  max_heading_deg: 40.753804
  curvature_model: paper
