namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using RosSharp.RosBridgeClient.Actions.Core;

/// <summary>
/// actionlib's status array, as the ROS 1 dialect adds it to the server core: published every
/// period and on change (at most once per <see cref="Coalescing"/>), listing ended goals for the
/// retention, and cancels that came before their goal (actionlib's goal and cancel travel on
/// different topics, so a cancel may overtake its goal; it is kept, and listed as recalling).
/// </summary>
/// <remarks>
/// Generic over the core's state types only so the core's tests can drive it with a fake wire;
/// the server uses it with actionlib's <see cref="RosSharp.RosBridgeClient.Actionlib.ActionStatus"/>.
/// Everything runs on the core's owner loop: the timers post back through the host.
/// </remarks>
internal sealed class StatusArray<TState, TEvent> : IServerStatus<TState, TEvent>
    where TState : struct, Enum
    where TEvent : struct, Enum
{
    /// <summary>The shortest time between two status arrays published on change.</summary>
    public static readonly TimeSpan Coalescing = TimeSpan.FromMilliseconds(50);

    // Cancels for goals not seen yet; bounded, because ids that never come would pile up.
    private const int RememberedCancelLimit = 1024;

    private readonly IStatusArrayWire<TState, TEvent> wire;
    private readonly Dictionary<string, RememberedCancel> remembered = new(StringComparer.Ordinal);
    private readonly Queue<string> rememberedOrder = new();
    private IServerStatusHost<TState, TEvent> host = default!;
    private State coalescing;
    private ITimer? coalesceTimer;
    private ITimer? periodic;
    private bool stopped;

    /// <param name="wire">Where the arrays go.</param>
    /// <param name="period">How often an array goes out even when nothing changes.</param>
    /// <param name="retention">How long an ended goal (and a remembered cancel) stays listed; zero forgets it as it ends.</param>
    public StatusArray(IStatusArrayWire<TState, TEvent> wire, TimeSpan period, TimeSpan retention)
    {
        this.wire = wire;
        Period = period;
        Retention = retention;
    }

    public TimeSpan Period { get; }

    public TimeSpan Retention { get; }

    /// <inheritdoc />
    public bool KeepsEnded => Retention > TimeSpan.Zero;

    /// <inheritdoc />
    public void Attach(IServerStatusHost<TState, TEvent> host) => this.host = host;

    /// <inheritdoc />
    public void Start()
    {
        if (stopped || periodic is not null)
        {
            return;
        }

        // The first array at once, here, so it is in order with what follows the start.
        periodic = host.Time.CreateTimer(static s => ((StatusArray<TState, TEvent>)s!).Post(static a => a.OnTick()), this, Period, Period);
        Publish();
    }

    /// <summary>
    /// On change, at most one array per <see cref="Coalescing"/>: the first change after a quiet
    /// interval at once, the rest folded into one at its end. Each array is read when it is
    /// published, so it never shows a goal older than what went out before it.
    /// </summary>
    public void Changed()
    {
        switch (coalescing)
        {
            case State.Idle:
                Publish();
                coalescing = State.Waiting;
                coalesceTimer ??= host.Time.CreateTimer(static s => ((StatusArray<TState, TEvent>)s!).Post(static a => a.OnCoalesceDue()), this, Timeout.InfiniteTimeSpan, Timeout.InfiniteTimeSpan);
                coalesceTimer.Change(Coalescing, Timeout.InfiniteTimeSpan);
                break;
            case State.Waiting:
                coalescing = State.Changed;
                break;
        }
    }

    /// <inheritdoc />
    public void PublishNow() => Publish();

    /// <inheritdoc />
    public void Quiet() => DisposeTimers();

    /// <inheritdoc />
    public void Stopped()
    {
        DisposeTimers();
        Publish();
        stopped = true;
    }

    /// <inheritdoc />
    public bool TakeCancelFor(string goalId) => remembered.Remove(goalId);

    /// <inheritdoc />
    public bool KeepCancel(string goalId, long stamp)
    {
        if (remembered.ContainsKey(goalId))
        {
            return true;
        }

        while (rememberedOrder.Count >= RememberedCancelLimit)
        {
            remembered.Remove(rememberedOrder.Dequeue());
        }

        remembered.Add(goalId, new RememberedCancel(goalId, stamp, host.Time.GetTimestamp()));
        rememberedOrder.Enqueue(goalId);
        return true;
    }

    private void Post(Action<StatusArray<TState, TEvent>> onLoop) => host.Post(() => onLoop(this));

    private void OnTick()
    {
        if (stopped || periodic is null)
        {
            return;
        }

        TimeProvider time = host.Time;
        long now = time.GetTimestamp();

        // One pass: removing each expired goal by itself is quadratic in a burst's thousands.
        host.Forget(goal => goal.EndedAt != 0 && time.GetElapsedTime(goal.EndedAt, now) >= Retention);

        // A remembered cancel is listed (as recalling) for as long as an ended goal.
        while (rememberedOrder.Count > 0
            && (!remembered.TryGetValue(rememberedOrder.Peek(), out RememberedCancel? oldest) || time.GetElapsedTime(oldest.At, now) >= Retention))
        {
            remembered.Remove(rememberedOrder.Dequeue());
        }

        Publish();
    }

    private void OnCoalesceDue()
    {
        if (coalescing == State.Changed && coalesceTimer is not null)
        {
            Publish();
            coalescing = State.Waiting;
            coalesceTimer.Change(Coalescing, Timeout.InfiniteTimeSpan);
        }
        else
        {
            coalescing = State.Idle;
        }
    }

    private void DisposeTimers()
    {
        periodic?.Dispose();
        coalesceTimer?.Dispose();
        periodic = null;
        coalesceTimer = null;
        coalescing = State.Idle;
    }

    private void Publish()
    {
        if (wire.CanPublishStatus)
        {
            wire.PublishStatus(host.Goals, remembered.Values.ToArray());
        }
    }

    private enum State
    {
        Idle,
        Waiting,
        Changed,
    }
}
