# riskpath suite scenario envelope-038 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (25.910754, 10.161712) m; the best-known value is in best_known.json.
frame: local
start: [-249.520374, 174.640955]
heading_deg: 175.276357
risks:
  - position: [-276.179936, 166.647501]
    peak: 0.683152
    decay: 0.0646371
risk_distance: edge
vehicle:
  wheelbase_m: 3.023713
  max_lateral_accel_g: 0.477765
  speed_mps: 10.07402
  radius_m: 1.4699
  max_heading_deg: 51.797335
  curvature_model: lateral_accel
