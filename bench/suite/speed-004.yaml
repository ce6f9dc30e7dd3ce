# riskpath suite scenario speed-004 (category speed; scripts/make-suite --seed 20250126)
# fast vehicle (12-15 m/s). Path frame: risk at (32.923992, 11.69564) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [32.923992, 11.69564]
    peak: 8.438722
    decay: 0.23987
risk_distance: edge
vehicle:
  wheelbase_m: 1.012158
  max_lateral_accel_g: 0.487022
  speed_mps: 12.235071
  radius_m: 3.486991
  max_heading_deg: 27.367508
  curvature_model: lateral_accel
