# The paper's real-vehicle test (§7): heading north, the risk 0.44" (13.558 m) ahead.
frame: geodetic
start: {lon_deg: "108°16′08.02″E", lat_deg: "34°31′47.02″N"}
heading_deg: 0
risks:
  - position: {lon_deg: 108d16m08.02sE, lat_deg: 34d31m47.46sN}
    peak: 1.0
    decay: 0.03
vehicle:
  wheelbase_m: 3.466
  max_lateral_accel_g: 0.4
  gravity_mps2: 10
  speed_mps: 4.0
  radius_m: 2.41
  curvature_model: paper
  max_steer_deg: 50
optimizer: {algorithm: iga, local_radius_m: 0.1}
