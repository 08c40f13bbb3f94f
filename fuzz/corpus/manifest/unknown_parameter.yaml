laneplan_map: 1
semantic: a.geojson
parameters:
  robot_radus: 0.3
