# origin written as a mapping, the way ROS 2 parameter files write poses
image: map.pgm
resolution: 0.05
origin: {x: -10.0, y: -5.0, yaw: 0.0}
