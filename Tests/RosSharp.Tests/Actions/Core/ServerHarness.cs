namespace RosSharp.Tests.Actions.Core;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Threading.Channels;
using System.Threading.Tasks;
using Microsoft.Extensions.Time.Testing;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.Actions.Ros1;

/// <summary>
/// A server core of one dialect with a fake wire (no socket) and a fake clock: tests post events,
/// step the clock, wait for the loop to be idle and read what was published, in order. A ROS 1
/// core gets actionlib's status array, as the ROS 1 server gives it one; a ROS 2 core gets none.
/// </summary>
internal sealed class ServerHarness<TState, TEvent> : IAsyncDisposable
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    public static readonly TimeSpan Timeout = TimeSpan.FromSeconds(10);

    private readonly Channel<string> handed = Channel.CreateUnbounded<string>();
    private readonly Channel<(string Id, TState Reached)> cancels = Channel.CreateUnbounded<(string, TState)>();

    public ServerHarness(ServerDialect<TState, TEvent> dialect, ServerPolicy policy = ServerPolicy.Concurrent, TimeSpan? retention = null)
    {
        Dialect = dialect;
        PublishesStatus = typeof(TEvent) == typeof(GoalEvent);
        Core = new ServerCore<TState, TEvent>(
            "/harness",
            dialect,
            policy,
            new ServerHandlers<TState, TEvent>
            {
                HandOver = goal => handed.Writer.TryWrite(goal.Id),
                CancelRequested = (goal, reached) => cancels.Writer.TryWrite((goal.Id, reached)),
            },
            Wire,
            new LogSink(null, null),
            Clock,
            PublishesStatus ? new StatusArray<TState, TEvent>(Wire, TimeSpan.FromMilliseconds(200), retention ?? TimeSpan.FromSeconds(5)) : null);
    }

    /// <summary>Whether the dialect publishes a status array (ROS 1's actionlib).</summary>
    public bool PublishesStatus { get; }

    public FakeTimeProvider Clock { get; } = new();

    public FakeWire Wire { get; } = new();

    public ServerDialect<TState, TEvent> Dialect { get; }

    public ServerCore<TState, TEvent> Core { get; }

    /// <summary>Every state the server table names.</summary>
    public static IReadOnlyList<TState> States(ServerDialect<TState, TEvent> dialect) =>
        dialect.Table.Keys.Select(k => k.From).Concat(dialect.Table.Values).Distinct().OrderBy(s => s).ToArray();

    /// <summary>Events that lead from the dialect's first state to <paramref name="target"/> (breadth first), or <c>null</c>.</summary>
    public static IReadOnlyList<TEvent>? PathTo(ServerDialect<TState, TEvent> dialect, TState target)
    {
        var paths = new Dictionary<TState, List<TEvent>> { [dialect.Initial] = new() };
        var frontier = new Queue<TState>(new[] { dialect.Initial });
        while (frontier.Count > 0)
        {
            TState from = frontier.Dequeue();
            foreach (KeyValuePair<(TState From, TEvent Event), TState> edge in dialect.Table.Where(e => e.Key.From.Equals(from)).OrderBy(e => e.Key.Event))
            {
                if (!paths.ContainsKey(edge.Value))
                {
                    paths[edge.Value] = paths[from].Append(edge.Key.Event).ToList();
                    frontier.Enqueue(edge.Value);
                }
            }
        }

        return paths.TryGetValue(target, out List<TEvent>? path) ? path : null;
    }

    public ServerGoal<TState, TEvent> NewGoal(string id, long stamp = 0) => new(id, stamp, Dialect);

    /// <summary>A goal that has arrived and been handed over.</summary>
    public async Task<ServerGoal<TState, TEvent>> ArriveAsync(string id, long stamp = 0)
    {
        ServerGoal<TState, TEvent> goal = NewGoal(id, stamp);
        Core.Arrive(goal, () => { });
        await IdleAsync();
        return goal;
    }

    public async Task<ServerCore<TState, TEvent>.Decision> DecideAsync(ServerGoal<TState, TEvent> goal, TEvent trigger, string? text = null, object? result = null)
    {
        ServerCore<TState, TEvent>.Decision decision = await Core.DecideAsync(goal, trigger, text, result).WaitAsync(Timeout);
        await IdleAsync();
        return decision;
    }

    public Task IdleAsync() => Core.WhenIdleAsync().WaitAsync(Timeout);

    /// <summary>Lets every status interval run out, so the next change is published at once and nothing is left due.</summary>
    public async Task SettleAsync()
    {
        for (int i = 0; i < 3; i++)
        {
            Clock.Advance(StatusArray<TState, TEvent>.Coalescing);
            await IdleAsync();
        }
    }

    /// <summary>The id of the next goal handed over (the hook runs on the user queue).</summary>
    public async Task<string> NextHandedAsync() => await handed.Reader.ReadAsync().AsTask().WaitAsync(Timeout);

    public bool AnyHanded => handed.Reader.TryPeek(out _);

    /// <summary>The next cancel hook run.</summary>
    public async Task<(string Id, TState Reached)> NextCancelAsync() => await cancels.Reader.ReadAsync().AsTask().WaitAsync(Timeout);

    public async ValueTask DisposeAsync() => await Core.StopAsync("the test ended").WaitAsync(Timeout);

    /// <summary>What the core published, in order, as text: <c>result id STATE</c>, <c>feedback id STATE</c>, <c>status id=STATE,…</c>.</summary>
    internal sealed class FakeWire : IServerWire<TState, TEvent>, IStatusArrayWire<TState, TEvent>
    {
        private readonly ConcurrentQueue<Publication> published = new();

        public bool CanPublishStatus { get; set; } = true;

        public IReadOnlyList<Publication> Published => published.ToArray();

        public IEnumerable<Publication> Results => published.Where(p => p.Kind == "result");

        public IEnumerable<Publication> Arrays => published.Where(p => p.Kind == "status");

        public void Clear() => published.Clear();

        public void PublishResult(ServerGoal<TState, TEvent> goal, TState status, object? result) =>
            published.Enqueue(new Publication("result", new[] { (goal.Id, status) }, goal.Text, result));

        public void PublishFeedback(ServerGoal<TState, TEvent> goal, TState status, object feedback) =>
            published.Enqueue(new Publication("feedback", new[] { (goal.Id, status) }, goal.Text, feedback));

        public void PublishStatus(IReadOnlyList<ServerGoal<TState, TEvent>> goals, IReadOnlyList<RememberedCancel> remembered) =>
            published.Enqueue(new Publication("status", goals.Select(g => (g.Id, g.State)).ToArray(), string.Join(",", remembered.Select(r => r.Id)), null));
    }

    internal sealed record Publication(string Kind, (string Id, TState State)[] Goals, string Text, object? Payload)
    {
        public TState StateOf(string id) => Goals.Single(g => g.Id == id).State;

        public bool Lists(string id) => Goals.Any(g => g.Id == id);
    }
}
