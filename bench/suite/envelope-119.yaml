# riskpath suite scenario envelope-119 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (6.067972, -4.19448) m; the best-known value is in best_known.json.
frame: local
start: [2.479555, -304.329563]
heading_deg: -117.744224
risks:
  - position: [-4.057499, -307.747292]
    peak: 1.737149
    decay: 0.0098574
risk_distance: edge
vehicle:
  wheelbase_m: 2.767771
  max_lateral_accel_g: 0.574558
  speed_mps: 9.508611
  radius_m: 3.979594
  max_heading_deg: 41.965204
  curvature_model: lateral_accel
