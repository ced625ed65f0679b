geometry_msgs/Vector3Stamped direction

float32 desired_distance

float32 min_distance
