# riskpath suite scenario envelope-138 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (23.317013, 0.099762) m; the best-known value is in best_known.json.
frame: local
start: [-276.928704, -303.568365]
heading_deg: 1.876944
risks:
  - position: [-253.627469, -302.704954]
    peak: 6.931795
    decay: 0.1366584
risk_distance: edge
vehicle:
  wheelbase_m: 1.803608
  max_lateral_accel_g: 0.787552
  speed_mps: 6.526796
  radius_m: 1.370377
  max_heading_deg: 57.198851
  curvature_model: lateral_accel
