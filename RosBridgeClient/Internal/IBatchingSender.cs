namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Threading;
using System.Threading.Tasks;

/// <summary>
/// A built-in transport that can hold small messages back and write several in one socket write
/// when the socket's writer says more follow at once. Internal so that
/// <see cref="Protocols.IProtocol"/> stays as user transports implement it.
/// </summary>
/// <remarks>
/// A loop of small publishes is otherwise bound by one system call per message: on the 2-core
/// benchmark machine a raw sender writing 16 frames per write got 1.3–1.6 times the frames through
/// our bridge that one writing each frame alone did (<c>README.md</c>, Benchmarks).
/// </remarks>
internal interface IBatchingSender
{
    /// <summary>
    /// Sends one whole text message; with <paramref name="more"/> the transport may keep its bytes
    /// back, up to its own bound, until a later send without it or <see cref="FlushAsync"/>.
    /// </summary>
    Task SendAsync(ReadOnlyMemory<byte> utf8Text, bool more, CancellationToken cancellationToken);

    /// <summary>Writes whatever is held back.</summary>
    Task FlushAsync(CancellationToken cancellationToken);
}
