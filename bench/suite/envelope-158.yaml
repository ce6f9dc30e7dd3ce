# riskpath suite scenario envelope-158 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (72.171881, -10.9756) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [72.171881, -10.9756]
    peak: 1.597969
    decay: 0.0110412
risk_distance: edge
vehicle:
  wheelbase_m: 1.179259
  max_lateral_accel_g: 0.374255
  speed_mps: 10.304803
  radius_m: 1.195927
  max_heading_deg: 51.002115
  curvature_model: paper
