# riskpath suite scenario corridor-025 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: none. Path frame: risk at (53.541185, -3.224793) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [53.541185, -3.224793]
    peak: 3.649571
    decay: 0.0071709
risk_distance: edge
vehicle:
  wheelbase_m: 2.061735
  max_lateral_accel_g: 0.293863
  speed_mps: 6.64452
  radius_m: 1.197475
  max_heading_deg: 22.160961
  curvature_model: lateral_accel
