# riskpath suite scenario start-state-005 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (27.76046, 7.566362) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [27.76046, 7.566362]
    peak: 0.12554
    decay: 0.4234277
risk_distance: edge
vehicle:
  wheelbase_m: 1.995229
  max_lateral_accel_g: 0.667681
  speed_mps: 13.163978
  radius_m: 2.769684
  max_heading_deg: 21.959275
  curvature_model: lateral_accel
start_state: {offset_m: 0.4287, heading_deg: -5.85512, curvature: -0.0047079}
