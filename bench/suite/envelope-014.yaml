# riskpath suite scenario envelope-014 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (10.09455, -6.888015) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [10.09455, -6.888015]
    peak: 3.595648
    decay: 0.0668753
risk_distance: edge
corridor: {left_m: 12.583381, right_m: 15.250182}
vehicle:
  wheelbase_m: 3.643159
  max_lateral_accel_g: 0.702012
  speed_mps: 3.310622
  radius_m: 0.8291
  max_heading_deg: 46.789346
  curvature_model: paper
