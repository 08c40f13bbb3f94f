laneplan_map: 1
semantic: a.geojson
parameters:
  robot_radius: [0.3, 0.4]
  potential_max: {a: 1}
