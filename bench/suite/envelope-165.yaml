# riskpath suite scenario envelope-165 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (56.016438, -8.335348) m; the best-known value is in best_known.json.
frame: local
start: [-291.617161, 23.393016]
heading_deg: 151.475409
risks:
  - position: [-336.853462, 57.466414]
    peak: 0.186026
    decay: 0.169089
risk_distance: edge
corridor: {left_m: 2.849552, right_m: 0}
vehicle:
  wheelbase_m: 3.91015
  max_lateral_accel_g: 0.448313
  speed_mps: 6.776898
  radius_m: 3.657033
  max_heading_deg: 23.153739
  curvature_model: lateral_accel
