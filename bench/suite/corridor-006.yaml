# riskpath suite scenario corridor-006 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: one-sided. Path frame: risk at (54.427492, 4.151779) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [54.427492, 4.151779]
    peak: 0.338293
    decay: 0.023088
risk_distance: edge
corridor: {left_m: 10.468836, right_m: 0}
vehicle:
  wheelbase_m: 1.304331
  max_lateral_accel_g: 0.692188
  speed_mps: 7.779083
  radius_m: 2.665529
  max_heading_deg: 44.592537
  curvature_model: lateral_accel
