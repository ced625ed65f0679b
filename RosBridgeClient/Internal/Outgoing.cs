namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Threading.Tasks;

/// <summary>
/// One message queued for a socket's writer: its JSON, who waits for it to be written, and
/// whether it is still wanted when its turn comes.
/// </summary>
internal readonly struct Outgoing
{
    public Outgoing(byte[] bytes, TaskCompletionSource<bool>? sent, Func<bool>? wanted, int? pooledLength = null)
    {
        Bytes = bytes;
        Sent = sent;
        Wanted = wanted;
        Length = pooledLength ?? bytes.Length;
        Pooled = pooledLength is not null;
    }

    /// <summary>The JSON, in the first <see cref="Length"/> bytes; a rented array when <see cref="Pooled"/>.</summary>
    public byte[] Bytes { get; }

    public int Length { get; }

    /// <summary>Whether <see cref="Bytes"/> came from <see cref="System.Buffers.ArrayPool{T}.Shared"/>, to go back there once written or dropped.</summary>
    public bool Pooled { get; }

    public ReadOnlyMemory<byte> Json => Bytes.AsMemory(0, Length);

    public TaskCompletionSource<bool>? Sent { get; }

    /// <summary>Whether the bytes are still to be written, asked just before writing them; always, when <c>null</c>.</summary>
    public Func<bool>? Wanted { get; }

    /// <summary>Gives a rented array back; called once, when the item is written, dropped or discarded.</summary>
    public void Release()
    {
        if (Pooled)
        {
            System.Buffers.ArrayPool<byte>.Shared.Return(Bytes);
        }
    }
}
