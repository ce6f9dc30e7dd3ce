# A risk on a bend of a road given in lon/lat (issue #16): the road runs north from the paper's
# test site (Xie et al., Drones 2025, §7), then bends east on a 40 m radius; a suspected device lies
# 1 m inside the bend. The road is a GeoJSON LineString (curved-road.geojson, beside this file;
# its points are illustrative). riskpath smooths it into a curvature-continuous road and plans a
# chain of quintics in its Frenet frame (arc length s, offset d; docs/model.md §13): the heading
# limit is relative to the road, the curvature limit counts the road's own turn.
#
#   riskpath plan examples/curved-road-geodetic.yaml --out bend.json --geojson bend.geojson --plot bend.png
frame: geodetic
start: {lon_deg: 108.268894, lat_deg: 34.529728}
global_path: curved-road.geojson   # or a list of {lon_deg, lat_deg}; exclusive with heading_deg
risks:
  - position: {lon_deg: 108.2690295, lat_deg: 34.530247}
    peak: 1.0
    decay: 0.1
risk_distance: edge
corridor: {left_m: 8, right_m: 8}  # the road and its verges, m either side of the centre line
vehicle:
  wheelbase_m: 3.0
  max_lateral_accel_g: 0.4
  speed_mps: 4.0
  radius_m: 2.7
  max_heading_deg: 45
optimizer: {seed: 1}
