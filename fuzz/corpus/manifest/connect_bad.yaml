laneplan_map: 1
semantic: nodes.geojson
parameters:
  connect: [both]
  connect: sideways
