namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Threading.Channels;
using System.Threading.Tasks;

/// <summary>
/// The single owner of an engine's state. Events posted from any thread — the socket's receive
/// loop, a timer, a user's call, a handler's task — are handled one at a time, in the order they
/// were posted, by one loop; the state the handler touches is touched by nothing else, so it needs
/// no lock. The loop holds no thread while it waits.
/// </summary>
/// <remarks>
/// The handler must not run user code or wait on it: user code runs on its own queue or task and
/// posts what it decides back as an event. A handler that throws is reported through the failure
/// callback and the loop goes on with the next event.
/// </remarks>
/// <typeparam name="TEvent">What the engine reacts to.</typeparam>
internal sealed class OwnerLoop<TEvent>
{
    private readonly Channel<Item> events = Channel.CreateUnbounded<Item>(
        new UnboundedChannelOptions { SingleReader = true, AllowSynchronousContinuations = false });

    private readonly Func<TEvent, ValueTask> handle;
    private readonly Action<TEvent, Exception> failed;

    /// <summary>Starts the loop on the thread pool.</summary>
    /// <param name="handle">Handles one event; it may await (a publication), and the next event waits for it.</param>
    /// <param name="failed">Told of an event whose handler threw.</param>
    public OwnerLoop(Func<TEvent, ValueTask> handle, Action<TEvent, Exception> failed)
    {
        this.handle = handle ?? throw new ArgumentNullException(nameof(handle));
        this.failed = failed ?? throw new ArgumentNullException(nameof(failed));
        Completion = Task.Run(RunAsync);
    }

    /// <summary>Ends once <see cref="Complete"/> was called and every event posted before it was handled.</summary>
    public Task Completion { get; }

    /// <summary>Queues <paramref name="value"/> behind everything posted before it; <c>false</c> once the loop is completed.</summary>
    public bool Post(TEvent value) => events.Writer.TryWrite(new Item(value, null));

    /// <summary>
    /// Completes when every event posted before this call has been handled (at once, with the
    /// loop's end, if it is completed). Tests use it to step the engine deterministically.
    /// </summary>
    public Task WhenIdleAsync()
    {
        var reached = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        return events.Writer.TryWrite(new Item(default, reached)) ? reached.Task : Completion;
    }

    /// <summary>Takes no more events; those already posted are still handled.</summary>
    public void Complete() => events.Writer.TryComplete();

    private async Task RunAsync()
    {
        ChannelReader<Item> reader = events.Reader;
        while (await reader.WaitToReadAsync().ConfigureAwait(false))
        {
            while (reader.TryRead(out Item item))
            {
                if (item.Barrier is not null)
                {
                    item.Barrier.TrySetResult(true);
                    continue;
                }

                try
                {
                    await handle(item.Event!).ConfigureAwait(false);
                }
#pragma warning disable CA1031 // One failed event must not stop the engine; the callback reports it.
                catch (Exception e)
#pragma warning restore CA1031
                {
                    failed(item.Event!, e);
                }
            }
        }

        // Barriers posted before Complete were read above; none can be left waiting.
    }

    private readonly record struct Item(TEvent? Event, TaskCompletionSource<bool>? Barrier);
}
