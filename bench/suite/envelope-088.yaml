# riskpath suite scenario envelope-088 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (65.071752, 2.944472) m; the best-known value is in best_known.json.
frame: local
start: [-477.824636, -106.724673]
heading_deg: -119.882763
risks:
  - position: [-507.69214, -164.611934]
    peak: 2.139733
    decay: 0.0212378
risk_distance: edge
vehicle:
  wheelbase_m: 2.564406
  max_lateral_accel_g: 0.60003
  speed_mps: 7.702668
  radius_m: 1.090076
  max_heading_deg: 34.594801
  curvature_model: lateral_accel
