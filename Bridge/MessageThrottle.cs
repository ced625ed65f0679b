namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Threading;

/// <summary>
/// Paces one client's messages on one topic as rosbridge's <c>throttle_rate</c> and
/// <c>queue_length</c> do: at most one message per <c>throttle_rate</c> ms; what arrives in
/// between waits in a queue that keeps the newest <c>queue_length</c> messages (with
/// <c>queue_length</c> 0 it is dropped, as rosbridge's plain throttle handler drops it).
/// </summary>
/// <remarks>A timer releases queued messages, so the publisher's read loop never waits for the interval.</remarks>
internal sealed class MessageThrottle : IDisposable
{
    private readonly object gate = new();
    private readonly BridgeConnection client;
    private readonly SendQueue.Lane lane;
    private readonly long intervalTicks;
    private readonly Queue<byte[]> waiting = new();
    private readonly Timer timer;
    private long lastSent;
    private bool sentAny;
    private bool armed;
    private bool disposed;

    public MessageThrottle(BridgeConnection client, SendQueue.Lane lane, int throttleRateMs, int queueLength)
    {
        this.client = client;
        this.lane = lane;
        ThrottleRate = throttleRateMs;
        QueueLength = queueLength;
        intervalTicks = throttleRateMs * Stopwatch.Frequency / 1000;
        timer = new Timer(static state => ((MessageThrottle)state!).Release(), this, Timeout.Infinite, Timeout.Infinite);
    }

    public int ThrottleRate { get; }

    public int QueueLength { get; }

    public void Offer(byte[] message)
    {
        lock (gate)
        {
            if (disposed)
            {
                return;
            }

            long now = Stopwatch.GetTimestamp();
            if (waiting.Count == 0 && !armed && IntervalPassed(now))
            {
                SendNow(message, now);
                return;
            }

            if (QueueLength == 0)
            {
                return;
            }

            waiting.Enqueue(message);
            while (waiting.Count > QueueLength)
            {
                waiting.Dequeue();
            }

            Arm(now);
        }
    }

    public void Dispose()
    {
        lock (gate)
        {
            disposed = true;
            waiting.Clear();
        }

        timer.Dispose();
    }

    private void Release()
    {
        lock (gate)
        {
            armed = false;
            if (disposed || waiting.Count == 0)
            {
                return;
            }

            long now = Stopwatch.GetTimestamp();
            if (!IntervalPassed(now))
            {
                // A timer may fire a little early; wait out the rest.
                Arm(now);
                return;
            }

            SendNow(waiting.Dequeue(), now);
            if (waiting.Count > 0)
            {
                Arm(now);
            }
        }
    }

    private bool IntervalPassed(long now) => !sentAny || now - lastSent >= intervalTicks;

    private void SendNow(byte[] message, long now)
    {
        client.SendDroppable(message, lane);
        lastSent = now;
        sentAny = true;
    }

    private void Arm(long now)
    {
        if (armed)
        {
            return;
        }

        armed = true;
        long remainingTicks = Math.Max(0, lastSent + intervalTicks - now);
        long dueMs = Math.Max(1, (remainingTicks * 1000 + Stopwatch.Frequency - 1) / Stopwatch.Frequency);
        timer.Change(dueMs, Timeout.Infinite);
    }
}
