# riskpath suite scenario envelope-035 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (48.622113, 6.465142) m; the best-known value is in best_known.json.
frame: local
start: [-443.884691, -189.146801]
heading_deg: -94.990378
risks:
  - position: [-441.673619, -238.146996]
    peak: 1.124899
    decay: 0.0383086
risk_distance: center
corridor: {left_m: 0, right_m: 12.396102}
vehicle:
  wheelbase_m: 2.887984
  max_lateral_accel_g: 0.209734
  speed_mps: 11.960622
  radius_m: 1.973582
  max_heading_deg: 56.552694
  curvature_model: paper
