namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Diagnostics;
using System.Threading;
using System.Threading.Tasks;

/// <summary>One open connection of the transport: its reader and writer, which stop together when it breaks.</summary>
internal sealed class SocketConnection
{
    private readonly CancellationTokenSource stop;

    private long lastReceived = Stopwatch.GetTimestamp();

    public SocketConnection(CancellationToken lifetime, bool restore, int number)
    {
        stop = CancellationTokenSource.CreateLinkedTokenSource(lifetime);
        Token = stop.Token;
        Restore = restore;
        Number = number;
    }

    /// <summary>Which connection of the socket this is, from 1.</summary>
    public int Number { get; }

    public CancellationToken Token { get; }

    /// <summary>Whether the writer first sends every announcement again: this connection replaces a broken one.</summary>
    public bool Restore { get; }

    /// <summary>Set once both loops are assigned; each loop, and whoever awaits them, waits for it first.</summary>
    public TaskCompletionSource<bool> Started { get; } = new(TaskCreationOptions.RunContinuationsAsynchronously);

    public Task Reader { get; set; } = Task.CompletedTask;

    public Task Writer { get; set; } = Task.CompletedTask;

    private readonly TaskCompletionSource<bool> breakReported = new(TaskCreationOptions.RunContinuationsAsynchronously);
    private int broken;

    /// <summary>
    /// Set while an <c>auth</c> written on this connection awaits the bridge's answer to what
    /// followed it: a bridge that closes the connection meanwhile has refused the authentication.
    /// </summary>
    public volatile bool AwaitingAuthentication;

    /// <summary>The last <c>error</c> status received while <see cref="AwaitingAuthentication"/>, which names why the bridge refused.</summary>
    public volatile string? RefusalText;

    /// <summary>When the last frame arrived, or the connection opened, as a <see cref="Stopwatch"/> timestamp.</summary>
    public long LastReceived => Interlocked.Read(ref lastReceived);

    /// <summary>The time since <paramref name="timestamp"/>, a <see cref="Stopwatch"/> timestamp.</summary>
    public static TimeSpan Since(long timestamp) =>
        TimeSpan.FromSeconds((Stopwatch.GetTimestamp() - timestamp) / (double)Stopwatch.Frequency);

    /// <summary>Notes that a frame arrived: the server is alive.</summary>
    public void Received() => Interlocked.Exchange(ref lastReceived, Stopwatch.GetTimestamp());

    /// <summary>Completes once the break has been reported, by whichever loop saw it first.</summary>
    public Task BreakReported => breakReported.Task;

    /// <summary>Whether the break was already reported.</summary>
    public bool IsBroken => Volatile.Read(ref broken) != 0;

    /// <summary>Marks the connection broken; true only for the first caller, who handles the break.</summary>
    public bool TryMarkBroken()
    {
        if (Interlocked.Exchange(ref broken, 1) != 0)
        {
            return false;
        }

        breakReported.TrySetResult(true);
        return true;
    }

    public void Stop() => stop.Cancel();

    public void Dispose() => stop.Dispose();
}
