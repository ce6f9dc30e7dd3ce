# riskpath suite scenario corridor-003 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (19.995643, -1.94405) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [19.995643, -1.94405]
    peak: 1.537938
    decay: 0.0178109
risk_distance: edge
corridor: {left_m: 11.601456, right_m: 13.9918}
vehicle:
  wheelbase_m: 2.330896
  max_lateral_accel_g: 0.720303
  speed_mps: 4.809819
  radius_m: 1.774103
  max_heading_deg: 58.070724
  curvature_model: paper
