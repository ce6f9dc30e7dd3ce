# riskpath suite scenario envelope-002 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (58.009432, 1.135795) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [58.009432, 1.135795]
    peak: 0.33993
    decay: 0.051071
risk_distance: edge
corridor: {left_m: 8.068989, right_m: 0}
vehicle:
  wheelbase_m: 1.576211
  max_lateral_accel_g: 0.329786
  speed_mps: 9.903531
  radius_m: 3.024183
  max_heading_deg: 52.141851
  curvature_model: lateral_accel
