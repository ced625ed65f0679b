namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;

/// <summary>Collects what a handler receives so a test can await it in order, with a timeout.</summary>
internal sealed class Inbox<T>
{
    private readonly Channel<T> items = Channel.CreateUnbounded<T>();

    public void Add(T item) => items.Writer.TryWrite(item);

    public bool TryTake(out T item) => items.Reader.TryRead(out item!);

    public async Task<T> NextAsync(TimeSpan? timeout = null)
    {
        TimeSpan limit = timeout ?? Wait.Default;
        using var cts = new CancellationTokenSource(limit);
        try
        {
            return await items.Reader.ReadAsync(cts.Token);
        }
        catch (OperationCanceledException)
        {
            throw new TimeoutException($"Nothing arrived within {limit.TotalSeconds:0.#} s.");
        }
    }

    public async Task<List<T>> TakeAsync(int count, TimeSpan? timeout = null)
    {
        var taken = new List<T>(count);
        using var cts = new CancellationTokenSource(timeout ?? Wait.Default);
        try
        {
            while (taken.Count < count)
            {
                taken.Add(await items.Reader.ReadAsync(cts.Token));
            }
        }
        catch (OperationCanceledException)
        {
            throw new TimeoutException($"Only {taken.Count} of {count} items arrived in time.");
        }

        return taken;
    }
}
