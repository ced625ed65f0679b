namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;

/// <summary>How an <see cref="ActionServer{TGoal, TFeedback, TResult}"/> behaves. Immutable; derive variants with <c>with</c>.</summary>
public sealed record ActionServerOptions
{
    /// <summary>The defaults: concurrent goals, status at 5 Hz, ended goals listed for 5 s, the type derived from the goal's name.</summary>
    public static ActionServerOptions Default { get; } = new();

    /// <summary>Whether goals run side by side or one at a time; <see cref="GoalPolicy.Concurrent"/> unless set.</summary>
    public GoalPolicy Policy { get; init; } = GoalPolicy.Concurrent;

    /// <summary>
    /// How often the status array is published even when nothing changes (it is also published
    /// on change, at most once per 50 ms); clients learn from it that the server exists. 200 ms (5 Hz, actionlib's default) unless set.
    /// </summary>
    public TimeSpan StatusPeriod { get; init; } = TimeSpan.FromMilliseconds(200);

    /// <summary>How long an ended goal stays in the status array, so clients see its end; 5 s (actionlib's default) unless set.</summary>
    public TimeSpan StatusRetention { get; init; } = TimeSpan.FromSeconds(5);

    /// <summary>The actionlib action type, <c>pkg/FooAction</c>; derived from the goal's name (<c>pkg/FooGoal</c>) unless set.</summary>
    public string? ActionType { get; init; }

    /// <summary>
    /// Where the server's own lines go (refused transitions, rejected goals, failed handlers,
    /// publications that could not be sent), as ROS# takes a log (<c>Console.WriteLine</c>,
    /// <c>Debug.Log</c>); the socket's log unless set.
    /// </summary>
    public Log? Log { get; init; }

    /// <summary>The clock of the status timers and stamps; tests set a fake one to step time by hand.</summary>
    internal TimeProvider Clock { get; init; } = TimeProvider.System;

    internal void Validate()
    {
        if (StatusPeriod <= TimeSpan.Zero)
        {
            throw new ArgumentException($"The status period must be positive, not {StatusPeriod}.", nameof(StatusPeriod));
        }

        if (StatusRetention < TimeSpan.Zero)
        {
            throw new ArgumentException($"The status retention cannot be negative, not {StatusRetention}.", nameof(StatusRetention));
        }

        if (!Enum.IsDefined(typeof(GoalPolicy), Policy))
        {
            throw new ArgumentException($"Unknown goal policy {Policy}.", nameof(Policy));
        }
    }
}
