namespace RosSharp.RosBridgeClient.Actions.Core;

using System;

/// <summary>
/// Derives an action's wire type names from its goal message's name, by the convention both
/// ROS generations follow: <c>pkg/FooGoal</c> belongs to <c>pkg/FooAction</c> (ROS 1, with
/// <c>pkg/FooActionGoal</c>, …), and <c>pkg/action/FooGoal</c> to <c>pkg/action/Foo</c> (ROS 2).
/// </summary>
internal static class ActionTypeNames
{
    private const string GoalSuffix = "Goal";

    /// <summary>The action's base name: <c>pkg/Foo</c> or <c>pkg/action/Foo</c>.</summary>
    public static string BaseOf<TGoal>()
        where TGoal : Message
    {
        string goal = Message.GetRosMessageName<TGoal>();
        if (!goal.EndsWith(GoalSuffix, StringComparison.Ordinal) || goal.Length == GoalSuffix.Length)
        {
            throw new ArgumentException($"The goal type {goal} does not end in 'Goal'; name the action type explicitly.");
        }

        return goal.Substring(0, goal.Length - GoalSuffix.Length);
    }
}
