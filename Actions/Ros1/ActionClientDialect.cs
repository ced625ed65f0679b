namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>actionlib as a client's engine sees it: statuses, ends, and what LOST means.</summary>
internal static class ActionClientDialect
{
    public static ClientDialect<ActionStatus> For(ActionlibTopics topics) => new()
    {
        Initial = ActionStatus.PENDING,
        IsTerminal = GoalTransitions.IsTerminal,
        CanReach = GoalTransitions.CanReach,
        Lost = ActionStatus.LOST,
        Recalled = ActionStatus.RECALLED,
        WaitsForServer = true,
        EndOfResult = EndOfResult,
        NoServer = $"no action server is publishing on {topics.Status}",
        Silent = silence => $"the action server on {topics.ActionName} stopped publishing its status for {silence.TotalSeconds:0.###} s",
        NoLongerListed = id => $"the action server on {topics.ActionName} no longer lists goal {id}",
    };

    private static (ActionStatus, string) EndOfResult(ActionStatus status, string text)
    {
        if (GoalTransitions.IsTerminal(status) && status != ActionStatus.LOST)
        {
            return (status, text);
        }

        // The result ends the goal whatever it says; a status that is not an end is the server's
        // defect. LOST, not ABORTED: ABORTED would claim the server gave up on the goal, while all
        // the client knows is that it cannot tell how the goal ended — actionlib's LOST.
        string code = Enum.IsDefined(typeof(ActionStatus), status) ? status.ToString() : $"{(int)status}, which is no actionlib_msgs/GoalStatus code (0 to 9)";
        return (ActionStatus.LOST, $"the server ended the goal with the status {code}" + (text.Length > 0 ? ": " + text : ""));
    }
}
