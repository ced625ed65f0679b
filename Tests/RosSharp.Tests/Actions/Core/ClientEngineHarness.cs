namespace RosSharp.Tests.Actions.Core;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Threading.Tasks;
using Microsoft.Extensions.Time.Testing;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Core;

/// <summary>
/// A client engine of either dialect over a fake wire and a fake clock: the tests post what the
/// wire would hear, step time by hand and wait for the loop (and each goal's queue) to be idle —
/// no sleeps, nothing left to chance.
/// </summary>
internal sealed class ClientEngineHarness<TState> : IAsyncDisposable
    where TState : struct, Enum
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);
    private int next;

    public ClientEngineHarness(ClientDialect<TState> dialect, bool connected = true)
    {
        Wire = new FakeClientWire { IsConnected = connected };
        Engine = new ClientEngine<TState, string, string, string>(dialect, Wire, new LogSink(null, null), "test client", Clock);
        Engine.Start();
    }

    public FakeTimeProvider Clock { get; } = new();

    public FakeClientWire Wire { get; }

    public ClientEngine<TState, string, string, string> Engine { get; }

    public ClientDialect<TState> Dialect => Engine.Dialect;

    /// <summary>Sends a goal and waits until the engine and the goal's queue handled it.</summary>
    public async Task<FakeGoal> SendAsync(bool reconnecting = false)
    {
        var goal = new FakeGoal(this, $"goal-{++next}");
        Engine.Send(goal.Entry, reconnecting);
        await IdleAsync(goal);
        return goal;
    }

    /// <summary>A status report listing each goal with its state (ROS 1's status array), on connection <paramref name="connection"/>.</summary>
    public void Report(int connection, params (FakeGoal Goal, TState State)[] entries)
    {
        var list = new List<StatusEntry<TState>>();
        foreach ((FakeGoal goal, TState state) in entries)
        {
            list.Add(new StatusEntry<TState>(goal.Id, state, "text of " + state));
        }

        Engine.PostStatus(list, connection);
    }

    /// <summary>Waits until the loop, and then each goal's queue, handled everything posted so far.</summary>
    public async Task IdleAsync(params FakeGoal[] goals)
    {
        await Engine.WhenIdleAsync().WaitAsync(Bound);
        foreach (FakeGoal goal in goals)
        {
            var drained = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
            goal.Entry.Queue.Post(() => drained.SetResult(true));
            await drained.Task.WaitAsync(Bound);
        }
    }

    /// <summary>Moves the fake clock on (its timers fire now) and waits for the loop.</summary>
    public async Task AdvanceAsync(TimeSpan by, params FakeGoal[] goals)
    {
        // In steps no longer than the watchdog's period, as a real clock would tick.
        TimeSpan step = TimeSpan.FromMilliseconds(50);
        for (TimeSpan done = TimeSpan.Zero; done < by; done += step)
        {
            Clock.Advance(by - done < step ? by - done : step);
        }

        await IdleAsync(goals);
    }

    /// <summary>Posts a result and disposal back to back, in the order given, and waits for both to be handled.</summary>
    public async Task RaceDisposalWithResultAsync(FakeGoal goal, TState end, bool resultFirst)
    {
        if (resultFirst)
        {
            Engine.PostResult(goal.Id, end, "", "result");
            Engine.Dispose();
        }
        else
        {
            Engine.Dispose();
            Engine.PostResult(goal.Id, end, "", "result");
        }

        await Engine.Completion.WaitAsync(Bound);
        await IdleAsync(goal);
    }

    /// <summary>Posts a result and disposal from two threads at once, and waits for both to be handled.</summary>
    public async Task RaceDisposalWithResultOnTwoThreadsAsync(FakeGoal goal, TState end)
    {
        using var go = new System.Threading.ManualResetEventSlim();
        Task result = Task.Run(() => { go.Wait(); Engine.PostResult(goal.Id, end, "", "result"); });
        Task dispose = Task.Run(() => { go.Wait(); Engine.Dispose(); });
        go.Set();
        await Task.WhenAll(result, dispose).WaitAsync(Bound);
        await Engine.Completion.WaitAsync(Bound);
        await IdleAsync(goal);
    }

    public async ValueTask DisposeAsync()
    {
        Engine.Dispose();
        await Engine.Completion.WaitAsync(Bound);
    }

    /// <summary>One goal and everything its receiver was told, in order.</summary>
    internal sealed class FakeGoal : IClientGoalReceiver<TState, string, string>
    {
        public FakeGoal(ClientEngineHarness<TState> harness, string id)
        {
            Id = id;
            Entry = new ClientGoal<TState, string, string, string>(id, harness.Clock.GetUtcNow().UtcDateTime, "payload of " + id, this, new SerialQueue(new LogSink(null, null), id), harness.Dialect.Initial);
            State = harness.Dialect.Initial;
        }

        public string Id { get; }

        public ClientGoal<TState, string, string, string> Entry { get; }

        /// <summary>The last state it was told (its status, then its end).</summary>
        public TState State { get; private set; }

        public List<TState> Statuses { get; } = new();

        public List<string> Feedback { get; } = new();

        public int Ends { get; private set; }

        public string? EndText { get; private set; }

        public string? ResultMessage { get; private set; }

        public bool Ended => Ends > 0;

        public void OnStatus(TState state, string text)
        {
            Statuses.Add(state);
            State = state;
        }

        public void OnFeedback(string message) => Feedback.Add(message);

        public void OnEnd(TState state, string text, string? message)
        {
            Ends++;
            State = state;
            EndText = text;
            ResultMessage = message;
        }
    }

    /// <summary>Records what the engine asks of the wire.</summary>
    internal sealed class FakeClientWire : IClientWire<TState, string, string, string>
    {
        public ConcurrentQueue<string> Sent { get; } = new();

        public ConcurrentQueue<CancelRequest> Cancels { get; } = new();

        public int ConnectionNumber { get; set; } = 1;

        public bool IsConnected { get; set; }

        public string? Refusal { get; set; }

        public bool Started { get; private set; }

        public bool Stopped { get; private set; }

        public void Start(ClientEngine<TState, string, string, string> engine) => Started = true;

        public string? Send(ClientGoal<TState, string, string, string> goal)
        {
            if (Refusal is null)
            {
                Sent.Enqueue(goal.Id);
            }

            return Refusal;
        }

        public Task Cancel(CancelRequest request)
        {
            Cancels.Enqueue(request);
            return Task.CompletedTask;
        }

        public void Stop() => Stopped = true;
    }
}
