namespace RosSharp.RosBridgeClient.Actions.Ros2;

/// <summary>How an <see cref="ActionServer{TGoal, TFeedback, TResult}"/> behaves. Immutable; derive variants with <c>with</c>.</summary>
public sealed record ActionServerOptions
{
    /// <summary>The defaults: concurrent goals, the type derived from the goal's name.</summary>
    public static ActionServerOptions Default { get; } = new();

    /// <summary>Whether goals run side by side or one at a time; <see cref="GoalPolicy.Concurrent"/> unless set.</summary>
    public GoalPolicy Policy { get; init; } = GoalPolicy.Concurrent;

    /// <summary>The ROS 2 action type, <c>pkg/action/Foo</c>; derived from the goal's name unless set.</summary>
    public string? ActionType { get; init; }

    /// <summary>
    /// Where the server's own lines go (refused transitions and goals, failed handlers, results
    /// that could not be sent), as ROS# takes a log (<c>Console.WriteLine</c>, <c>Debug.Log</c>);
    /// the socket's log unless set.
    /// </summary>
    public Log? Log { get; init; }
}
