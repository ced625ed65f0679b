string[] joint_names

moveit_msgs/JointLimits[] limits

string[] link_names
