namespace RosSharp.Bridge.Compression;

/// <summary>The wire names of <see cref="TopicCompression"/>.</summary>
internal static class TopicCompressions
{
    /// <summary>The compression called <paramref name="name"/> (<c>null</c> is <c>none</c>).</summary>
    /// <exception cref="OperationRefusedException">rosbridge knows no such compression.</exception>
    public static TopicCompression Parse(string? name) => name switch
    {
        null or "none" => TopicCompression.None,
        "png" => TopicCompression.Png,
        "cbor" => TopicCompression.Cbor,
        "cbor-raw" => TopicCompression.CborRaw,
        _ => throw new OperationRefusedException($"subscribe: compression '{name}' is unknown; use none, png, cbor or cbor-raw."),
    };

    /// <summary>The wire name of <paramref name="compression"/>.</summary>
    public static string Name(this TopicCompression compression) => compression switch
    {
        TopicCompression.Png => "png",
        TopicCompression.Cbor => "cbor",
        TopicCompression.CborRaw => "cbor-raw",
        _ => "none",
    };
}
