# laneplan map (format 1), written by laneplan::io::write_map
laneplan_map: 1
name: garage-parked-70
semantic: garage_in_use.geojson
occupancy: garage_in_use_occupancy.yaml
parameters:
  connect_angle_deg: 30.0  # (0, 180] deg: alpha_min of Eq. (2): max heading change from a lane to its successor
  connect_distance: 0.5  # (0, 100] m: d_min of Eq. (2): max gap from a lane end to a successor start
  reverse_angle_deg: 150.0  # [90, 180] deg: theta_threshold of Alg. 1: min heading difference of reverse lanes
  reverse_distance: 8.0  # (0, 1000] m: d_threshold of Alg. 1: max lateral distance of reverse lanes
  robot_radius: 0.35  # [0, 10] m: obstacle inflation of the static layer
  potential_sigma: 1.0  # (0, 100] m: sigma of Eq. (4)
  potential_max: 100.0  # (0, 65535]: p0 of Eq. (4)
  grid_resolution: 0.05  # [0.005, 5] m: cell size of rasterised layers
  potential_weight: 1.0  # [0, 100]: w of the grid step cost length x (1 + w p/p0) inside intersections
