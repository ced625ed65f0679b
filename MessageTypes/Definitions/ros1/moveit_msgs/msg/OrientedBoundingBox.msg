geometry_msgs/Pose pose

geometry_msgs/Point32 extents
