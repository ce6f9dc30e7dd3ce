# riskpath suite scenario start-state-035 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (45.556253, -4.865142) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [45.556253, -4.865142]
    peak: 0.496189
    decay: 0.2479307
risk_distance: edge
corridor: {left_m: 19.252092, right_m: 19.189905}
vehicle:
  wheelbase_m: 1.946317
  max_lateral_accel_g: 0.638399
  speed_mps: 3.895576
  radius_m: 1.001486
  max_heading_deg: 40.649565
  curvature_model: lateral_accel
start_state: {offset_m: -1.647834, heading_deg: 23.891053, curvature: 0.2467787}
