namespace RosSharp.Bridge.Compression;

using System;
using System.Collections.Generic;
using System.Text.Json;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// One relayed <c>publish</c> and its encodings, each made at most once however many subscribers
/// want it (as rosbridge's <c>OutgoingMessage</c> caches them). Used under
/// <see cref="TopicRouter"/>'s lock, which is what makes the lazy caching safe.
/// </summary>
internal sealed class OutgoingPublish
{
    private readonly string topic;
    private readonly string? type;
    private readonly IReadOnlyList<MessageShape>? shapes;
    private byte[]? png;
    private byte[]? cbor;
    private byte[]? raw;
    private string? rawError;
    private string? cborError;

    /// <param name="topic">The topic it was published on.</param>
    /// <param name="type">The topic's type, if known.</param>
    /// <param name="json">The publish as JSON text, with its message checked against <paramref name="conformer"/>'s type.</param>
    /// <param name="conformer">The topic's type as the bridge knows it, so that the CBOR form has rosbridge's byte strings and typed arrays; <c>null</c> when it has no definition.</param>
    public OutgoingPublish(string topic, string? type, byte[] json, MessageConformer? conformer = null)
    {
        this.topic = topic;
        this.type = type;
        shapes = conformer?.Shapes;
        Json = json;
    }

    /// <summary>The publish as JSON text, as every uncompressed subscriber gets it.</summary>
    public byte[] Json { get; }

    /// <summary>The frame for <paramref name="compression"/>, or <c>null</c> with <paramref name="error"/> when this message has no such form (cbor-raw of a message that does not fit its type).</summary>
    public byte[]? For(TopicCompression compression, out string? error)
    {
        error = null;
        switch (compression)
        {
            case TopicCompression.Png:
                return png ??= PngWriter.Message(Json);
            case TopicCompression.Cbor:
                if (cbor is null && cborError is null)
                {
                    try
                    {
                        using JsonDocument document = Parse();
                        cbor = JsonToCbor.Publish(topic, document.RootElement.GetProperty("msg"), shapes, Json.Length);
                    }
                    catch (JsonException e)
                    {
                        // Only a message nested past any ROS type's depth gets here; it goes nowhere rather than wrong.
                        cborError = e.Message;
                    }
                }

                error = cborError;
                return cbor;
            case TopicCompression.CborRaw:
                if (raw is null && rawError is null)
                {
                    using JsonDocument document = Parse();
                    byte[]? serialized = Ros1Serializer.Serialize(type ?? "", document.RootElement.GetProperty("msg"), out rawError);
                    if (serialized is not null)
                    {
                        raw = JsonToCbor.RawPublish(topic, serialized, DateTimeOffset.UtcNow);
                    }
                }

                error = rawError;
                return raw;
            default:
                return Json;
        }
    }

    // The JSON envelope is already UTF-8, so parsing it costs no transcoding of the message text.
    private JsonDocument Parse() => JsonDocument.Parse(Json, new JsonDocumentOptions { MaxDepth = 256 });
}
