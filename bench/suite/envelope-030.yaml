# riskpath suite scenario envelope-030 (category envelope; scripts/make-suite --seed 20250126)
# wide envelope draw. Path frame: risk at (39.959852, 2.418806) m; the best-known value is in best_known.json.
frame: local
start: [254.519767, 424.450977]
heading_deg: 79.817059
risks:
  - position: [259.203632, 464.209018]
    peak: 1.062767
    decay: 0.0329298
risk_distance: edge
corridor: {left_m: 15.963825, right_m: 8.835344}
vehicle:
  wheelbase_m: 1.833956
  max_lateral_accel_g: 0.780984
  speed_mps: 9.894644
  radius_m: 3.325215
  max_heading_deg: 47.092224
  curvature_model: lateral_accel
