# riskpath suite scenario envelope-167 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (78.882185, 10.18534) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [78.882185, 10.18534]
    peak: 0.546392
    decay: 0.0145057
risk_distance: edge
vehicle:
  wheelbase_m: 3.535305
  max_lateral_accel_g: 0.168116
  speed_mps: 3.877528
  radius_m: 0.905212
  max_heading_deg: 31.004905
  curvature_model: paper
