namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeProtocol.Fragments;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// A socket's one writer: drains its outgoing queue onto the transport, first replaying the
/// announcements on a connection that replaces a broken one. Only this writes to the transport
/// while a connection is open, so what is queued goes out in order and fragments are never interleaved.
/// </summary>
internal sealed class OutgoingWriter
{
    private readonly IProtocol protocol;
    private readonly ISerializer serializer;
    private readonly int? fragmentSize;
    private readonly OutgoingQueue<Outgoing> outgoing;
    private readonly Announcements announcements;
    private readonly IBatchingSender? batching;

    public OutgoingWriter(IProtocol protocol, ISerializer serializer, int? fragmentSize, OutgoingQueue<Outgoing> outgoing, Announcements announcements)
    {
        this.protocol = protocol;
        this.serializer = serializer;
        this.fragmentSize = fragmentSize;
        this.outgoing = outgoing;
        this.announcements = announcements;
        batching = protocol as IBatchingSender;
    }

    /// <summary>
    /// Writes until the queue is completed and empty, or <paramref name="token"/> stops the
    /// connection (then it throws <see cref="OperationCanceledException"/>). A transport failure
    /// fails the item being written and is thrown, for the socket to treat as a lost connection.
    /// </summary>
    /// <param name="restore">Whether every announcement goes out again first: the connection replaces a broken one.</param>
    /// <param name="token">Stops the writing when the connection ends.</param>
    public async Task RunAsync(bool restore, CancellationToken token)
    {
        if (restore)
        {
            // Everything set up before the break goes first, so queued publishes, calls and
            // goals find their advertisements and subscriptions in place on the new bridge.
            foreach (byte[] announcement in announcements.InOrder())
            {
                await SendWholeOrInFragmentsAsync(announcement, more: true, token).ConfigureAwait(false);
            }

            await FlushAsync(token).ConfigureAwait(false);
        }

        while (await outgoing.WaitToTakeAsync(token).ConfigureAwait(false))
        {
            while (outgoing.TryTake(out Outgoing item, out bool more))
            {
                try
                {
                    if (item.Wanted is { } wanted && !wanted())
                    {
                        item.Sent?.TrySetResult(true);
                        continue;
                    }

                    // What is queued behind this one lets the transport write them together.
                    await SendWholeOrInFragmentsAsync(item.Json, more, token).ConfigureAwait(false);
                    if (item.Sent is { } sent)
                    {
                        // Sent means written to the connection, so a held message first goes out.
                        await FlushAsync(token).ConfigureAwait(false);
                        sent.TrySetResult(true);
                    }
                }
                catch (Exception e)
                {
                    item.Sent?.TrySetException(e);
                    throw;
                }
                finally
                {
                    // The transport is done with the bytes once its send has completed, whichever
                    // way: a held message was copied.
                    item.Release();
                }
            }

            // Nothing left to keep company with: what is held goes out before the writer waits.
            await FlushAsync(token).ConfigureAwait(false);
        }
    }

    private Task FlushAsync(CancellationToken token) => batching?.FlushAsync(token) ?? Task.CompletedTask;

    private Task SendAsync(ReadOnlyMemory<byte> json, bool more, CancellationToken token) =>
        batching is null ? protocol.SendAsync(json, token) : batching.SendAsync(json, more, token);

    /// <summary>
    /// Writes one message, as <c>fragment</c> operations when its JSON text is longer than
    /// <see cref="RosSocketOptions.FragmentSize"/>. rosbridge's defragmentation.py joins a
    /// series in arrival order and keys it by id across all its clients, so the slices go out in
    /// order, back to back on this one writer, under an id no other socket uses.
    /// </summary>
    private async Task SendWholeOrInFragmentsAsync(ReadOnlyMemory<byte> json, bool more, CancellationToken token)
    {
        if (fragmentSize is not int size || FragmentSlicer.SliceIfLonger(json.Span, size) is not { } slices)
        {
            await SendAsync(json, more, token).ConfigureAwait(false);
            return;
        }

        string id = $"fragment:{Guid.NewGuid():N}";
        for (int num = 0; num < slices.Count; num++)
        {
            byte[] fragment = serializer.Serialize(new FragmentMessage { id = id, data = slices[num], num = num, total = slices.Count });
            await protocol.SendAsync(fragment, token).ConfigureAwait(false);
        }
    }
}
