namespace RosSharp.Tests.Interop;

using System;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Tests.Bridge;
using Xunit;
using Ros1Time = RosSharp.RosBridgeClient.MessageTypes.Std.Time;

// Our ROS 1 actionlib messages against roslibjs's ActionClient and SimpleActionServer, sent and
// read on the five actionlib topics by the test itself: what roslibjs sends must read into our
// message classes, and what they write must be what roslibjs reads. (The ROS 1 action engine
// is tested against the same peers where it lives.)
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class Ros1MessageInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public async Task Our_cancel_preempts_the_goal_at_a_roslibjs_SimpleActionServer(bool byId)
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        NodePeer server = await run.StartReadyPeerAsync("ros1-simple-action-server.mjs", "--server", run.Name, "--mode", "preempt");
        RosSocket socket = await run.ConnectAsync();
        var feedback = new Inbox<FibonacciActionFeedback>();
        var results = new Inbox<FibonacciActionResult>();
        socket.Subscribe<FibonacciActionFeedback>(run.Name + "/feedback", feedback.Add);
        socket.Subscribe<FibonacciActionResult>(run.Name + "/result", results.Add);
        string goalTopic = socket.Advertise<FibonacciActionGoal>(run.Name + "/goal");
        string cancelTopic = socket.Advertise<GoalID>(run.Name + "/cancel");
        await socket.PingAsync();
        string goalId = "rossharp_" + Guid.NewGuid().ToString("N");

        await socket.PublishAsync(goalTopic, new FibonacciActionGoal { goal_id = { id = goalId, stamp = new Ros1Time { secs = 1_700_000_000 } }, goal = { order = 5 } });
        FibonacciActionFeedback first = await feedback.NextAsync(Limit);
        // An empty id with a zero stamp cancels every goal, as actionlib says.
        await socket.PublishAsync(cancelTopic, byId ? new GoalID { id = goalId } : new GoalID());
        FibonacciActionResult result = await results.NextAsync(Limit);

        Assert.Equal(goalId, first.status.goal_id.id);
        Assert.Equal(new[] { 0, 1 }, first.feedback.sequence);
        Assert.Equal(goalId, result.status.goal_id.id);
        Assert.Equal(GoalStatus.PREEMPTED, result.status.status);
        // roslibjs's setPreempted sends no result field: it reads as an empty result, not a failure.
        Assert.Empty(result.result.sequence);
        Assert.Equal(goalId, (await server.NextAsync("goal")).Str("goal_id"));
        await server.NextAsync("cancel_received");
        await server.EndsWithAsync("preempted");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task A_roslibjs_ActionClient_goal_and_cancel_read_into_our_messages_and_our_answers_end_its_goal_preempted()
    {
        await using var run = await InteropSession.StartAsync("fibonacci");
        RosSocket socket = await run.ConnectAsync();
        var goals = new Inbox<FibonacciActionGoal>();
        var cancels = new Inbox<GoalID>();
        socket.Subscribe<FibonacciActionGoal>(run.Name + "/goal", goals.Add);
        socket.Subscribe<GoalID>(run.Name + "/cancel", cancels.Add);
        // Latched, so the client's wait for the server ends whenever it subscribes.
        string status = socket.Advertise<GoalStatusArray>(run.Name + "/status", latch: true);
        string feedback = socket.Advertise<FibonacciActionFeedback>(run.Name + "/feedback");
        string result = socket.Advertise<FibonacciActionResult>(run.Name + "/result");
        await socket.PublishAsync(status, new GoalStatusArray());
        await socket.PingAsync();

        NodePeer client = await run.StartPeerAsync("ros1-action-client.mjs", "--server", run.Name, "--order", "6", "--cancel-after-feedback", "1");
        FibonacciActionGoal goal = await goals.NextAsync(Limit);
        var active = new GoalStatus { goal_id = goal.goal_id, status = GoalStatus.ACTIVE };
        await socket.PublishAsync(feedback, new FibonacciActionFeedback { status = active, feedback = { sequence = new[] { 0, 1 } } });
        GoalID cancel = await cancels.NextAsync(Limit);
        await socket.PublishAsync(result, new FibonacciActionResult { status = { goal_id = goal.goal_id, status = GoalStatus.PREEMPTED }, result = { sequence = new[] { 0, 1 } } });
        JsonElement end = await client.EndsWithAsync("result");

        // roslibjs sends a goal id of its own with a zero stamp, and no header.
        Assert.StartsWith("goal_", goal.goal_id.id);
        Assert.Equal((0u, 0u), (goal.goal_id.stamp.secs, goal.goal_id.stamp.nsecs));
        Assert.Equal(6, goal.goal.order);
        // Goal.cancel publishes {id} alone: the stamp reads as zero.
        Assert.Equal(goal.goal_id.id, cancel.id);
        Assert.Equal(0u, cancel.stamp.secs);
        Assert.Equal(GoalStatus.PREEMPTED, end.At("status").GetInt32());
        Assert.Equal(new[] { 0, 1 }, end.Ints("values", "sequence"));
        Assert.Equal(new[] { 0, 1 }, client.Events.OfKind("feedback").Single().Ints("values", "sequence"));
        run.AssertBridgeLoggedNoErrors();
    }
}
