namespace RosSharp.Tests.Support.Ros1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.RosBridgeClient.Actionlib;

/// <summary>
/// A bare actionlib participant on the five Fibonacci topics, speaking the generated message
/// classes (so it also proves the engine's wire matches them): it sends
/// goals and cancels with any id and stamp a test needs, can play a server by publishing statuses
/// and results, and records everything it hears.
/// </summary>
public sealed class ActionlibPeer
{
    private const string ActionType = "actionlib_tutorials/FibonacciAction";
    private readonly RosSocket socket;
    private readonly string goalPublication;
    private readonly string cancelPublication;
    private readonly string statusPublication;
    private readonly string resultPublication;
    private readonly string feedbackPublication;

    private ActionlibPeer(RosSocket socket, string action)
    {
        this.socket = socket;
        socket.Subscribe<GoalStatusArray>(action + "/status", GoalStatusArray.RosMessageName, Statuses.Enqueue, queue_length: 0);
        socket.Subscribe<FibonacciActionResult>(action + "/result", ActionType + "Result", Results.Enqueue, queue_length: 0);
        socket.Subscribe<FibonacciActionFeedback>(action + "/feedback", ActionType + "Feedback", Feedback.Enqueue, queue_length: 0);
        socket.Subscribe<FibonacciActionGoal>(action + "/goal", ActionType + "Goal", Goals.Enqueue, queue_length: 0);
        socket.Subscribe<GoalID>(action + "/cancel", GoalID.RosMessageName, Cancels.Enqueue, queue_length: 0);
        goalPublication = socket.Advertise(action + "/goal", ActionType + "Goal");
        cancelPublication = socket.Advertise(action + "/cancel", GoalID.RosMessageName);
        statusPublication = socket.Advertise(action + "/status", GoalStatusArray.RosMessageName);
        resultPublication = socket.Advertise(action + "/result", ActionType + "Result");
        feedbackPublication = socket.Advertise(action + "/feedback", ActionType + "Feedback");
    }

    public ConcurrentQueue<GoalStatusArray> Statuses { get; } = new();

    public ConcurrentQueue<FibonacciActionResult> Results { get; } = new();

    public ConcurrentQueue<FibonacciActionFeedback> Feedback { get; } = new();

    public ConcurrentQueue<FibonacciActionGoal> Goals { get; } = new();

    public ConcurrentQueue<GoalID> Cancels { get; } = new();

    public static async Task<ActionlibPeer> ConnectAsync(RelayFixture fixture, string action) =>
        new(await fixture.ConnectAsync(), action);

    public static Time Stamp(DateTime utc) => RosTime.From(utc);

    /// <summary>Waits until a server's status array has arrived, so the server is listening for goals.</summary>
    public Task WaitForServerAsync() => Eventually.TrueAsync(() => !Statuses.IsEmpty, "the server publishes its status");

    public void SendGoal(string id, Time stamp, int order) =>
        socket.Publish(goalPublication, new FibonacciActionGoal
        {
            goal_id = new GoalID { id = id, stamp = stamp },
            goal = new FibonacciGoal { order = order },
        });

    public void Cancel(string id, Time stamp) => socket.Publish(cancelPublication, new GoalID { id = id, stamp = stamp });

    public void PublishStatus(params GoalStatus[] statuses) =>
        socket.Publish(statusPublication, new GoalStatusArray { status_list = statuses });

    public void PublishResult(GoalStatus status, FibonacciResult result) =>
        socket.Publish(resultPublication, new FibonacciActionResult { status = status, result = result });

    public void PublishFeedback(GoalStatus status, FibonacciFeedback feedback) =>
        socket.Publish(feedbackPublication, new FibonacciActionFeedback { status = status, feedback = feedback });

    /// <summary>The latest listed status of <paramref name="id"/>, if any array listed it.</summary>
    public GoalStatus? LatestStatusOf(string id) =>
        Statuses.Reverse().Select(a => a.status_list.FirstOrDefault(s => s.goal_id.id == id)).FirstOrDefault(s => s is not null);

    public FibonacciActionResult? ResultOf(string id) => Results.FirstOrDefault(r => r.status.goal_id.id == id);

    public Task<FibonacciActionResult> WaitForResultAsync(string id) => WaitForAsync(() => ResultOf(id), $"the result of {id}");

    public async Task<GoalStatus> WaitForStatusAsync(string id, byte status)
    {
        await Eventually.TrueAsync(() => LatestStatusOf(id)?.status == status, $"{id} is listed with status {(ActionStatus)status}");
        return LatestStatusOf(id)!;
    }

    private static async Task<T> WaitForAsync<T>(Func<T?> find, string what)
        where T : class
    {
        await Eventually.TrueAsync(() => find() is not null, what);
        return find()!;
    }
}
