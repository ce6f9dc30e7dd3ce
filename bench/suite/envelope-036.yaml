# riskpath suite scenario envelope-036 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (50.388032, -6.451541) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [50.388032, -6.451541]
    peak: 6.866819
    decay: 0.0140963
risk_distance: edge
corridor: {left_m: 0.47845, right_m: 0.112638}
vehicle:
  wheelbase_m: 3.444367
  max_lateral_accel_g: 0.116519
  speed_mps: 7.67848
  radius_m: 1.920414
  max_heading_deg: 55.147724
  curvature_model: paper
