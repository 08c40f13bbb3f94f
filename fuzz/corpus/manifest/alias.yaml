base: &p {robot_radius: 0.2}
laneplan_map: 1
semantic: a.geojson
parameters: *p
