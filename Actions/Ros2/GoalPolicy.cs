namespace RosSharp.RosBridgeClient.Actions.Ros2;

/// <summary>How an <see cref="ActionServer{TGoal, TFeedback, TResult}"/> treats goals that arrive while others are under way.</summary>
public enum GoalPolicy
{
    /// <summary>Every goal is taken on at once, and they run side by side (rclpy's and rclcpp's default).</summary>
    Concurrent,

    /// <summary>
    /// ROS#'s ROS 2 server: one goal at a time. Goals that arrive meanwhile wait their turn, in
    /// the order they arrived; one canceled while it waits ends canceled at once, never handed over.
    /// </summary>
    Queued,
}
