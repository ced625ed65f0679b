namespace RosSharp.RosBridgeProtocol.Buffers;

using System;
using System.Buffers;

/// <summary>
/// An <see cref="IBufferWriter{T}"/> over arrays rented from <see cref="ArrayPool{T}.Shared"/>:
/// a large publish serialized here and returned to the pool once written leaves no large-object
/// garbage behind, where a fresh array per message would leave one of its size each time.
/// </summary>
public sealed class PooledBufferWriter : IBufferWriter<byte>
{
    private byte[] buffer;
    private int written;

    /// <summary>A writer that starts with at least <paramref name="initialCapacity"/> bytes.</summary>
    public PooledBufferWriter(int initialCapacity = 4096)
    {
        buffer = ArrayPool<byte>.Shared.Rent(initialCapacity);
    }

    /// <summary>The bytes written so far.</summary>
    public ReadOnlySpan<byte> WrittenSpan => buffer.AsSpan(0, written);

    /// <summary>The bytes written so far.</summary>
    public ReadOnlyMemory<byte> WrittenMemory => buffer.AsMemory(0, written);

    /// <summary>How many bytes the rented array holds.</summary>
    public int Capacity => buffer.Length;

    /// <summary>Starts over in the same array.</summary>
    public void Clear() => written = 0;

    /// <inheritdoc />
    public void Advance(int count) => written += count;

    /// <inheritdoc />
    public Memory<byte> GetMemory(int sizeHint = 0)
    {
        Ensure(sizeHint);
        return buffer.AsMemory(written);
    }

    /// <inheritdoc />
    public Span<byte> GetSpan(int sizeHint = 0)
    {
        Ensure(sizeHint);
        return buffer.AsSpan(written);
    }

    /// <summary>Hands over the rented array and how many of its bytes were written; the caller returns it to the pool.</summary>
    public (byte[] Buffer, int Length) Detach()
    {
        (byte[], int) result = (buffer, written);
        buffer = Array.Empty<byte>();
        written = 0;
        return result;
    }

    /// <summary>Returns the array to the pool, unless it was detached; the writer may be written to again, renting anew.</summary>
    public void Release()
    {
        if (buffer.Length > 0)
        {
            ArrayPool<byte>.Shared.Return(buffer);
        }

        buffer = Array.Empty<byte>();
        written = 0;
    }

    private void Ensure(int sizeHint)
    {
        int needed = Math.Max(sizeHint, 1);
        if (buffer.Length - written >= needed)
        {
            return;
        }

        long grown = Math.Max((long)buffer.Length * 2, (long)written + needed);
        byte[] bigger = ArrayPool<byte>.Shared.Rent((int)Math.Min(grown, int.MaxValue));
        buffer.AsSpan(0, written).CopyTo(bigger);
        if (buffer.Length > 0)
        {
            ArrayPool<byte>.Shared.Return(buffer);
        }

        buffer = bigger;
    }
}
