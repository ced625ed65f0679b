namespace RosSharp.RosBridgeClient.Actions.Ros2;

/// <summary>What can happen to a ROS 2 goal on the server; <see cref="GoalTransitions"/> says where each leads.</summary>
internal enum GoalEvent
{
    Accept,
    Reject,
    Execute,
    CancelRequest,
    Succeed,
    Abort,
    Canceled,
}
