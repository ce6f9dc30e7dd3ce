# riskpath suite scenario envelope-103 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (29.85554, 3.79588) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [29.85554, 3.79588]
    peak: 0.108014
    decay: 0.0902987
risk_distance: edge
vehicle:
  wheelbase_m: 1.057355
  max_lateral_accel_g: 0.710756
  speed_mps: 10.051995
  radius_m: 3.204294
  max_heading_deg: 56.77857
  curvature_model: paper
