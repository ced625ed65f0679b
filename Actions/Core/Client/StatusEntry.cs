namespace RosSharp.RosBridgeClient.Actions.Core;

/// <summary>One goal's line in a server's status report (an actionlib status array entry).</summary>
internal readonly record struct StatusEntry<TState>(string GoalId, TState State, string Text)
    where TState : struct;
