# riskpath suite scenario envelope-031 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (31.358551, 9.72294) m; the best-known value is in best_known.json.
frame: local
start: [-210.381033, -316.291444]
heading_deg: 104.465401
risks:
  - position: [-227.628962, -288.355746]
    peak: 0.527675
    decay: 0.0885019
risk_distance: edge
vehicle:
  wheelbase_m: 2.786621
  max_lateral_accel_g: 0.100157
  speed_mps: 11.256466
  radius_m: 1.683019
  max_heading_deg: 33.892771
  curvature_model: lateral_accel
