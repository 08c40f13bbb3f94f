laneplan_map: 1
semantic: "a\u00e9\x00.geojson"
name: |
  multi
  line
