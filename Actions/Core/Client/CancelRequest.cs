namespace RosSharp.RosBridgeClient.Actions.Core;

using System;

/// <summary>
/// Which goals a cancel asks for, by actionlib's rules: one goal by id; every goal stamped at or
/// before a time; or, with neither, every goal. ROS 2 cancels by id only.
/// </summary>
internal readonly record struct CancelRequest(string? GoalId, DateTime? AtOrBefore)
{
    public static CancelRequest All => new(null, null);

    public bool IsOneGoal => GoalId is { Length: > 0 };

    public bool Matches(string goalId, DateTime stamp) =>
        IsOneGoal ? string.Equals(GoalId, goalId, StringComparison.Ordinal)
        : AtOrBefore is not DateTime at || stamp <= at;
}
