# riskpath suite scenario envelope-056 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (30.426441, 7.537406) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [30.426441, 7.537406]
    peak: 4.386182
    decay: 0.0605133
risk_distance: edge
vehicle:
  wheelbase_m: 1.482793
  max_lateral_accel_g: 0.279347
  speed_mps: 3.497163
  radius_m: 0.60781
  max_heading_deg: 50.542519
  curvature_model: paper
