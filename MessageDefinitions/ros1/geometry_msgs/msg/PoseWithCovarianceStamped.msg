Header header
PoseWithCovariance pose
