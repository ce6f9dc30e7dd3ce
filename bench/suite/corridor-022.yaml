# riskpath suite scenario corridor-022 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (14.111447, -0.983492) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [14.111447, -0.983492]
    peak: 1.416809
    decay: 0.0089198
risk_distance: edge
corridor: {left_m: 0, right_m: 7.354155}
vehicle:
  wheelbase_m: 2.035915
  max_lateral_accel_g: 0.595265
  speed_mps: 6.979737
  radius_m: 3.183975
  max_heading_deg: 43.365879
  curvature_model: lateral_accel
