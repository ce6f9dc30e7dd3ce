# riskpath suite scenario start-state-003 (category start-state; scripts/make-suite --seed 20250126)
# start state off the global path (offset, heading, curvature). Path frame: risk at (6.085151, -0.734552) m; the best-known value is in best_known.json.
frame: local
start: [0, 0]
heading_deg: 0
risks:
  - position: [6.085151, -0.734552]
    peak: 1.42352
    decay: 0.1120674
risk_distance: edge
vehicle:
  wheelbase_m: 2.542503
  max_lateral_accel_g: 0.171402
  speed_mps: 8.442645
  radius_m: 0.878147
  max_heading_deg: 57.440726
  curvature_model: lateral_accel
start_state: {offset_m: 2.105348, heading_deg: -39.539598, curvature: -0.0054335}
