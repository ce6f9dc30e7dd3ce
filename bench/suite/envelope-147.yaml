# riskpath suite scenario envelope-147 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (12.852601, 9.625351) m; the best-known value is in best_known.json.
frame: local
start: [-409.155826, -12.950642]
heading_deg: 179.809584
risks:
  - position: [-422.040345, -22.533226]
    peak: 0.158213
    decay: 0.1508169
risk_distance: edge
vehicle:
  wheelbase_m: 1.036623
  max_lateral_accel_g: 0.286114
  speed_mps: 5.04149
  radius_m: 3.727526
  max_heading_deg: 53.778091
  curvature_model: lateral_accel
