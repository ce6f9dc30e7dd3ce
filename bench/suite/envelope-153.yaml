# riskpath suite scenario envelope-153 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (56.427254, 9.573187) m; the best-known value is in best_known.json.
frame: local
start: [-397.982667, 341.007353]
heading_deg: -11.959296
risks:
  - position: [-340.796439, 338.680082]
    peak: 0.820056
    decay: 0.0112122
risk_distance: edge
vehicle:
  wheelbase_m: 2.401512
  max_lateral_accel_g: 0.471747
  speed_mps: 3.975505
  radius_m: 3.839491
  max_heading_deg: 44.640228
  curvature_model: lateral_accel
