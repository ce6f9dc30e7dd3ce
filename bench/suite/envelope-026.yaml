# riskpath suite scenario envelope-026 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (16.862144, -2.814139) m; the best-known value is in best_known.json.
frame: local
start: [-418.390154, -31.746929]
heading_deg: 79.503958
risks:
  - position: [-412.551366, -15.679575]
    peak: 0.150028
    decay: 0.4056408
risk_distance: center
vehicle:
  wheelbase_m: 3.826833
  max_lateral_accel_g: 0.381963
  speed_mps: 3.10299
  radius_m: 2.493322
  max_heading_deg: 35.556082
  curvature_model: lateral_accel
