laneplan_map: 1
name: demo-garage
semantic: garage.geojson
occupancy: garage_occupancy.yaml
parameters:
  connect_angle_deg: 30
  connect_distance: 0.5
  reverse_angle_deg: 150
  reverse_distance: 8.0
  robot_radius: 0.35
  potential_sigma: 1.0
  potential_max: 100
  grid_resolution: 0.05
  potential_weight: 1
