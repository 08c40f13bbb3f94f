laneplan_map: 1
semantic: a.geojson
author: me
semantic: b.geojson
