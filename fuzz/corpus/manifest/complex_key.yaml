? [a, b]
: 1
laneplan_map: 1
semantic: a.geojson
