{laneplan_map: 1, semantic: "a.geojson", parameters: {grid_resolution: .inf, potential_sigma: .nan}}
