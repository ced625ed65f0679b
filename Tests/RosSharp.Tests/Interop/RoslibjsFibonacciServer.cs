namespace RosSharp.Tests.Interop;

using System;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.Tests.Bridge;
using Xunit;

/// <summary>
/// The roslibjs Fibonacci server of one ROS generation, as the interop tests that are the same for
/// both drive it: ROS 1's <c>SimpleActionServer</c> (ros1-simple-action-server.mjs) or ROS 2's
/// <c>Action.advertise</c> (ros2-action-server.mjs). What each reports of a goal differs, and that
/// difference is said here: the ROS 1 server sees our goal id and echoes it in its end event; the
/// ROS 2 advertiser sees the bridge's own <c>action_goal:&lt;action&gt;:&lt;uuid&gt;</c>.
/// </summary>
internal sealed class RoslibjsFibonacciServer
{
    private static readonly RoslibjsFibonacciServer Ros1 = new(
        "ros1-simple-action-server.mjs",
        "--server",
        received => received.At("goal", "order").GetInt32(),
        (received, goalId, action) => Assert.Equal(goalId, received.Str("goal_id")),
        (ended, goalId) => Assert.Equal(goalId, ended.Str("goal_id")));

    private static readonly RoslibjsFibonacciServer Ros2 = new(
        "ros2-action-server.mjs",
        "--action",
        received => received.At("args", "order").GetInt32(),
        // The advertiser sees the bridge's id, not ours.
        (received, goalId, action) => Assert.StartsWith($"action_goal:{action}:", received.Str("id")),
        (ended, goalId) => { });

    private readonly string script;
    private readonly string nameOption;
    private readonly Func<JsonElement, int> orderOf;
    private readonly Action<JsonElement, string, string> assertGoalId;
    private readonly Action<JsonElement, string> assertEndGoalId;

    private RoslibjsFibonacciServer(string script, string nameOption, Func<JsonElement, int> orderOf, Action<JsonElement, string, string> assertGoalId, Action<JsonElement, string> assertEndGoalId)
    {
        this.script = script;
        this.nameOption = nameOption;
        this.orderOf = orderOf;
        this.assertGoalId = assertGoalId;
        this.assertEndGoalId = assertEndGoalId;
    }

    /// <summary>The server for <c>ros1</c> or <c>ros2</c>.</summary>
    public static RoslibjsFibonacciServer Of(string dialect) => dialect switch
    {
        "ros1" => Ros1,
        "ros2" => Ros2,
        _ => throw new ArgumentOutOfRangeException(nameof(dialect), dialect, "expected ros1 or ros2"),
    };

    /// <summary>Starts the server for the session's action in <paramref name="mode"/> (succeed, …) and waits for its <c>ready</c>.</summary>
    public Task<NodePeer> StartAsync(InteropSession run, string mode) =>
        run.StartReadyPeerAsync(script, nameOption, run.Name, "--mode", mode);

    /// <summary>The order of the goal the server reported in its <c>goal</c> event.</summary>
    public int OrderOf(JsonElement received) => orderOf(received);

    /// <summary>Checks the id the server reported in its <c>goal</c> event against our goal's <paramref name="goalId"/>.</summary>
    public void AssertGoalId(JsonElement received, string goalId, string action) => assertGoalId(received, goalId, action);

    /// <summary>Checks the id in the server's end event (<c>succeeded</c>, …), where it names ours.</summary>
    public void AssertEndGoalId(JsonElement ended, string goalId) => assertEndGoalId(ended, goalId);
}
