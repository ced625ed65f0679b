Header header

Pose[] poses
