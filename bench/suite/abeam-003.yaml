# riskpath suite scenario abeam-003 (category abeam; scripts/make-suite --seed 20250126)
# risk abeam (a few metres ahead, to the side). Path frame: risk at (5.631907, 3.220874) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.631907, 3.220874]
    peak: 8.304427
    decay: 0.0597409
risk_distance: edge
vehicle:
  wheelbase_m: 3.074448
  max_lateral_accel_g: 0.523078
  speed_mps: 10.258123
  radius_m: 1.794854
  max_heading_deg: 52.479049
  curvature_model: lateral_accel
