namespace RosSharp.RosBridgeClient;

using System;
using System.Collections.Concurrent;
using System.Threading;

/// <summary>
/// Runs posted work one item at a time, in order, on the thread pool — never on the poster's
/// thread. Each consumer (a subscription, an advertised service, a goal) has its own queue, so a
/// handler that blocks or throws delays only itself. An idle queue holds no thread and no task.
/// </summary>
internal sealed class SerialQueue
{
    private readonly ConcurrentQueue<Action> items = new();
    private readonly LogSink log;
    private readonly string owner;
    private int draining;

    /// <summary>A queue whose failures are logged to <paramref name="log"/> under the name <paramref name="owner"/>.</summary>
    public SerialQueue(LogSink log, string owner)
    {
        this.log = log;
        this.owner = owner;
    }

    /// <summary>Queues <paramref name="work"/>; it runs after everything posted before it, on the thread pool.</summary>
    public void Post(Action work)
    {
        items.Enqueue(work);
        if (Interlocked.CompareExchange(ref draining, 1, 0) == 0)
        {
            ThreadPool.QueueUserWorkItem(static state => ((SerialQueue)state!).Drain(), this);
        }
    }

    private void Drain()
    {
        while (true)
        {
            while (items.TryDequeue(out Action? work))
            {
                try
                {
                    work();
                }
#pragma warning disable CA1031 // A user handler may throw anything; it must not stop delivery.
                catch (Exception e)
#pragma warning restore CA1031
                {
                    log.Error($"A handler of {owner} threw; later messages are still delivered.", e);
                }
            }

            Volatile.Write(ref draining, 0);
            // Work posted between the last TryDequeue and the reset above would otherwise wait.
            if (items.IsEmpty || Interlocked.CompareExchange(ref draining, 1, 0) != 0)
            {
                return;
            }
        }
    }
}
