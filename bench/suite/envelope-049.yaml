# riskpath suite scenario envelope-049 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (36.811473, 5.312023) m; the best-known value is in best_known.json.
frame: local
start: [-302.560178, 386.369988]
heading_deg: -6.427514
risks:
  - position: [-265.385432, 387.527719]
    peak: 0.247496
    decay: 0.0158242
risk_distance: edge
vehicle:
  wheelbase_m: 2.247672
  max_lateral_accel_g: 0.128454
  speed_mps: 3.680258
  radius_m: 0.551509
  max_heading_deg: 57.228609
  curvature_model: paper
