namespace RosSharp.Tests.Support;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Protocols;

/// <summary>
/// A transport that passes everything to another, except that while it is held no send
/// completes: the connection takes nothing, exactly as when a server stops reading and the
/// kernel's buffers are full, but without depending on how large those buffers are.
/// </summary>
public sealed class GatedProtocol : IProtocol
{
    private readonly IProtocol inner;
    private TaskCompletionSource<bool> open = NewOpen();
    private int sends;

    /// <summary>Wraps <paramref name="inner"/>, open.</summary>
    public GatedProtocol(IProtocol inner)
    {
        this.inner = inner;
        open.TrySetResult(true);
    }

    /// <summary>How many sends have started, held ones included.</summary>
    public int Sends => Volatile.Read(ref sends);

    /// <inheritdoc />
    public Uri Uri => inner.Uri;

    /// <inheritdoc />
    public bool IsAlive => inner.IsAlive;

    /// <summary>From now on, sends wait until <see cref="Release"/>.</summary>
    public void Hold() => Interlocked.Exchange(ref open, NewOpen());

    /// <summary>
    /// Whether a held send ignores its token and waits for <see cref="Release"/> regardless, as
    /// websocket-sharp's blocking send does; otherwise a canceled token ends it.
    /// </summary>
    public bool HeldSendsIgnoreCancellation { get; set; }

    /// <summary>Lets held and later sends through.</summary>
    public void Release() => Volatile.Read(ref open).TrySetResult(true);

    /// <inheritdoc />
    public Task ConnectAsync(CancellationToken cancellationToken) => inner.ConnectAsync(cancellationToken);

    /// <inheritdoc />
    public async Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken)
    {
        Interlocked.Increment(ref sends);
        Task gate = Volatile.Read(ref open).Task;
        await (HeldSendsIgnoreCancellation ? gate : gate.WaitAsync(cancellationToken)).ConfigureAwait(false);
        await inner.SendAsync(utf8Text, cancellationToken).ConfigureAwait(false);
    }

    /// <inheritdoc />
    public Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken) => inner.ReceiveAsync(cancellationToken);

    /// <inheritdoc />
    public Task CloseAsync(CancellationToken cancellationToken) => inner.CloseAsync(cancellationToken);

    /// <inheritdoc />
    public ValueTask DisposeAsync() => inner.DisposeAsync();

    private static TaskCompletionSource<bool> NewOpen() => new(TaskCreationOptions.RunContinuationsAsynchronously);
}
