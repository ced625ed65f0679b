geometry_msgs/Transform[] transforms

geometry_msgs/Twist[] velocities

geometry_msgs/Twist[] accelerations

duration time_from_start
