namespace RosSharp.RosBridgeClient.Actions.Ros2;

/// <summary>A goal as <c>send_action_goal</c> carries it, with the options of its request.</summary>
internal sealed record OutgoingGoal<TGoal>(TGoal Goal, bool Feedback, int? FragmentSize, string? Compression);
