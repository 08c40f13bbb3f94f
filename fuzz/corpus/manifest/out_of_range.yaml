laneplan_map: 1
semantic: a.geojson
parameters:
  connect_angle_deg: 270
  robot_radius: -1
