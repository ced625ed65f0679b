namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System.Buffers;
using Newtonsoft.Json;

/// <summary>
/// Newtonsoft's readers and writers over the shared array pool: a reader's character buffer grows
/// to the longest string it meets (the base64 of a megabyte image is 1.4 million characters), and
/// renting it keeps that from being fresh large-object garbage with every message.
/// </summary>
internal sealed class CharArrayPool : IArrayPool<char>
{
    public static CharArrayPool Instance { get; } = new();

    public char[] Rent(int minimumLength) => ArrayPool<char>.Shared.Rent(minimumLength);

    public void Return(char[]? array)
    {
        if (array is not null)
        {
            ArrayPool<char>.Shared.Return(array);
        }
    }
}
