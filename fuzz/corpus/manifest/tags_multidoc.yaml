%YAML 1.2
---
laneplan_map: !!int 1
semantic: !!str a.geojson
occupancy:
parameters:
...
---
second: doc
