# riskpath suite scenario corridor-004 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: tight. Path frame: risk at (20.444878, -5.95707) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [20.444878, -5.95707]
    peak: 0.550654
    decay: 0.0575161
risk_distance: edge
corridor: {left_m: 0.301826, right_m: 7.419961}
vehicle:
  wheelbase_m: 1.774151
  max_lateral_accel_g: 0.554185
  speed_mps: 5.251776
  radius_m: 0.768891
  max_heading_deg: 24.714189
  curvature_model: lateral_accel
