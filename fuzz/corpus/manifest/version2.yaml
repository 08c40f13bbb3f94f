laneplan_map: 2
semantic: a.geojson
