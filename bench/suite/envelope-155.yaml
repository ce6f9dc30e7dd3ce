# riskpath suite scenario envelope-155 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (44.028886, 5.228602) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [44.028886, 5.228602]
    peak: 3.705753
    decay: 0.0164108
risk_distance: edge
vehicle:
  wheelbase_m: 1.931672
  max_lateral_accel_g: 0.556279
  speed_mps: 9.352105
  radius_m: 0.847341
  max_heading_deg: 57.305608
  curvature_model: lateral_accel
