# riskpath suite scenario start-state-011 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (57.745551, 4.29003) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [57.745551, 4.29003]
    peak: 4.75675
    decay: 0.0280357
risk_distance: edge
vehicle:
  wheelbase_m: 3.339665
  max_lateral_accel_g: 0.522933
  speed_mps: 6.791686
  radius_m: 2.951226
  max_heading_deg: 48.583303
  curvature_model: lateral_accel
start_state: {offset_m: 0, heading_deg: 4.485615, curvature: -0.0509153}
