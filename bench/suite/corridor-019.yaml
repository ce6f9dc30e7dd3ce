# riskpath suite scenario corridor-019 (category corridor; scripts/make-suite --seed 20250126)
# corridor variant: wide. Path frame: risk at (30.801026, -3.493847) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [30.801026, -3.493847]
    peak: 2.863142
    decay: 0.0666641
risk_distance: edge
corridor: {left_m: 11.379958, right_m: 29.013794}
vehicle:
  wheelbase_m: 3.451917
  max_lateral_accel_g: 0.22737
  speed_mps: 1.604877
  radius_m: 1.628562
  max_heading_deg: 32.896196
  curvature_model: lateral_accel
