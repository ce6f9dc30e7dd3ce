# riskpath suite scenario envelope-105 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (5.085141, 4.944728) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [5.085141, 4.944728]
    peak: 0.12603
    decay: 0.3699187
risk_distance: edge
corridor: {left_m: 0, right_m: 11.381099}
vehicle:
  wheelbase_m: 1.254758
  max_lateral_accel_g: 0.538356
  speed_mps: 1.271784
  radius_m: 1.23819
  max_heading_deg: 45.502965
  curvature_model: lateral_accel
