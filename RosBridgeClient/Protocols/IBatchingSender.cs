namespace RosSharp.RosBridgeClient.Protocols;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// An optional capability of an <see cref="IProtocol"/>: it can hold small messages back and
/// write several in one socket write when the <see cref="RosSocket"/>'s writer says more follow
/// at once. A socket whose transport implements this sends through it instead of
/// <see cref="IProtocol.SendAsync"/>; one that does not gets one <see cref="IProtocol.SendAsync"/>
/// per message, as before.
/// </summary>
/// <remarks>
/// <para>
/// A loop of small publishes is otherwise bound by one system call per message: on a 2-core
/// machine a sender writing 16 frames per write got 1.3–1.6 times the frames through the bridge
/// that one writing each frame alone did. <see cref="WebSocketNetProtocol"/> implements it (on
/// netstandard2.1 without holding anything back).
/// </para>
/// <para>
/// The socket calls these from its one writer, never concurrently with each other or with
/// <see cref="IProtocol.SendAsync"/>. After a send with <c>more</c>, it calls either another send
/// or <see cref="FlushAsync"/> before it waits for more to send, so nothing is held indefinitely.
/// It may call <see cref="IProtocol.SendAsync"/> in between (the slices of a long message go that
/// way), which must write what is held back first, so messages keep their order.
/// A transport that also implements <see cref="INonRetainingSender"/> must copy what it holds back:
/// the bytes it was given may be reused once the send's task has completed.
/// </para>
/// </remarks>
public interface IBatchingSender
{
    /// <summary>
    /// Sends one whole text message; with <paramref name="more"/> the transport may keep its bytes
    /// back, up to its own bound, until a later send without it or <see cref="FlushAsync"/>.
    /// </summary>
    /// <param name="utf8Text">The message, UTF-8 JSON text.</param>
    /// <param name="more">Whether the writer has more messages to send right after this one.</param>
    /// <param name="cancellationToken">Stops the send; the connection is then to be treated as broken.</param>
    Task SendAsync(ReadOnlyMemory<byte> utf8Text, bool more, CancellationToken cancellationToken);

    /// <summary>Writes whatever is held back.</summary>
    /// <param name="cancellationToken">Stops the write; the connection is then to be treated as broken.</param>
    Task FlushAsync(CancellationToken cancellationToken);
}
