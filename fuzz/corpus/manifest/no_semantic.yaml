laneplan_map: 1
name: x
