Header header

geometry_msgs/Vector3 min_corner

geometry_msgs/Vector3 max_corner
