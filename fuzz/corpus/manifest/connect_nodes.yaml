laneplan_map: 1
name: nodes
semantic: nodes.geojson
parameters:
  connect: nodes
  connect_distance: 0.5
