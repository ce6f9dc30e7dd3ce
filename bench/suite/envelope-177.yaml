# riskpath suite scenario envelope-177 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (51.932306, -0.25057) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [51.932306, -0.25057]
    peak: 0.767173
    decay: 0.2965915
risk_distance: center
corridor: {left_m: 0, right_m: 5.695678}
vehicle:
  wheelbase_m: 1.564976
  max_lateral_accel_g: 0.278283
  speed_mps: 12.978555
  radius_m: 1.316479
  max_heading_deg: 29.508947
  curvature_model: paper
