# riskpath suite scenario start-state-018 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (34.692752, -7.824535) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [34.692752, -7.824535]
    peak: 0.160965
    decay: 0.1730656
risk_distance: center
vehicle:
  wheelbase_m: 3.617806
  max_lateral_accel_g: 0.469951
  speed_mps: 10.073755
  radius_m: 2.840082
  max_heading_deg: 22.766062
  curvature_model: lateral_accel
start_state: {offset_m: -1.160959, heading_deg: 7.258676, curvature: 0.0108134}
