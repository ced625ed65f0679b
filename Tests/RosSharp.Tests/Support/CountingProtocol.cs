namespace RosSharp.Tests.Support;

using System;
using System.Text;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Protocols;

/// <summary>
/// A transport that passes everything to another and counts what goes through: the frames
/// received, and the messages sent that contain a given text. Being a test's own
/// <see cref="IProtocol"/>, it also shows what a socket does on a user-written transport.
/// </summary>
public sealed class CountingProtocol : IProtocol
{
    private readonly IProtocol inner;
    private readonly string counted;
    private int sentCounted;
    private int received;

    /// <summary>Wraps <paramref name="inner"/>, counting the sent messages that contain <paramref name="counted"/>.</summary>
    public CountingProtocol(IProtocol inner, string counted)
    {
        this.inner = inner;
        this.counted = counted;
    }

    /// <summary>How many sent messages contained the counted text.</summary>
    public int SentCounted => Volatile.Read(ref sentCounted);

    /// <summary>How many frames were received.</summary>
    public int Received => Volatile.Read(ref received);

    /// <inheritdoc />
    public Uri Uri => inner.Uri;

    /// <inheritdoc />
    public bool IsAlive => inner.IsAlive;

    /// <inheritdoc />
    public Task ConnectAsync(CancellationToken cancellationToken) => inner.ConnectAsync(cancellationToken);

    /// <inheritdoc />
    public Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken)
    {
        if (Encoding.UTF8.GetString(utf8Text.Span).Contains(counted, StringComparison.Ordinal))
        {
            Interlocked.Increment(ref sentCounted);
        }

        return inner.SendAsync(utf8Text, cancellationToken);
    }

    /// <inheritdoc />
    public async Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken)
    {
        byte[]? frame = await inner.ReceiveAsync(cancellationToken).ConfigureAwait(false);
        if (frame is not null)
        {
            Interlocked.Increment(ref received);
        }

        return frame;
    }

    /// <inheritdoc />
    public Task CloseAsync(CancellationToken cancellationToken) => inner.CloseAsync(cancellationToken);

    /// <inheritdoc />
    public ValueTask DisposeAsync() => inner.DisposeAsync();
}
