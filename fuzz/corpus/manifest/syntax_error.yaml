laneplan_map: 1
semantic: [a.geojson
name: x
