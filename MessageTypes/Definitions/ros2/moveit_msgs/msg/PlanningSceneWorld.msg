CollisionObject[] collision_objects

octomap_msgs/OctomapWithPose octomap
