namespace RosSharp.Bridge.Types;

using System.Collections.Generic;
using System.Text.Json;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Checks and completes the messages of one type the bridge has a definition for. A name of
/// the short form <c>pkg/Name</c> may have a definition in each dialect (rosbridge's ROS 2
/// branch takes the short form too): then a message is taken as ROS 1 if it fits there, else
/// as ROS 2, and refused with ROS 1's reason when it fits neither.
/// </summary>
internal sealed class MessageConformer
{
    private readonly IReadOnlyList<MessageShape> candidates;

    public MessageConformer(IReadOnlyList<MessageShape> candidates)
    {
        this.candidates = candidates;
    }

    /// <summary>The type's definitions, in the order messages are tried against them.</summary>
    public IReadOnlyList<MessageShape> Shapes => candidates;

    /// <summary>The type's name as the first dialect that defines it writes it.</summary>
    public string TypeName => candidates[0].TypeName;

    /// <summary>A <c>msg</c> or <c>values</c>: checked, its missing fields filled, its fields in definition order.</summary>
    /// <exception cref="ConformanceException">It does not fit the type; the text names the field.</exception>
    public RawJson Conform(RawJson message) => Apply(message, ShapeWriter.Write);

    /// <summary>An <c>args</c> of a service call or goal, read as rosbridge reads it (an object, a list of the fields in order, or nothing).</summary>
    /// <exception cref="ConformanceException">It does not fit the type; the text names the field.</exception>
    public RawJson ConformArguments(RawJson args) => Apply(args, ShapeWriter.WriteArguments);

    /// <summary>
    /// The whole <c>publish</c> frame to relay for <paramref name="message"/> on
    /// <paramref name="topic"/>: the message checked and completed as <see cref="Conform"/> does,
    /// written in UTF-8 straight from the parsed frame it came in, so a large message is copied
    /// once and never turned into text (see <see cref="PublishFrame"/>).
    /// </summary>
    /// <exception cref="ConformanceException">It does not fit the type; the text names the field.</exception>
    public byte[] ConformPublish(string topic, JsonElement message) =>
        ConformFrame(message, (msg, write) => PublishFrame.Write(topic, msg, write));

    /// <summary>
    /// A frame to relay with <paramref name="message"/> in it, checked and completed as
    /// <see cref="Conform"/> does: <paramref name="frame"/> writes the frame around the writer it
    /// is given, which writes the message under one of the type's definitions.
    /// </summary>
    /// <exception cref="ConformanceException">It does not fit the type; the text names the field.</exception>
    public byte[] ConformFrame(JsonElement message, System.Func<JsonElement, System.Action<Utf8JsonWriter, JsonElement>, byte[]> frame)
    {
        ConformanceException? first = null;
        foreach (MessageShape shape in candidates)
        {
            try
            {
                return frame(message, (writer, msg) => ShapeWriter.WriteTo(writer, shape, msg));
            }
            catch (ConformanceException e)
            {
                first ??= e;
            }
        }

        throw first!;
    }

    private RawJson Apply(RawJson json, System.Func<MessageShape, JsonElement, string> write)
    {
        JsonDocument document;
        try
        {
            document = JsonDocument.Parse(json.Text, new JsonDocumentOptions { MaxDepth = 256 });
        }
        catch (JsonException)
        {
            throw new ConformanceException($"the {TypeName} message is nested too deeply to be read");
        }

        using JsonDocument parsed = document;
        ConformanceException? first = null;
        foreach (MessageShape shape in candidates)
        {
            try
            {
                return new RawJson(write(shape, document.RootElement));
            }
            catch (ConformanceException e)
            {
                first ??= e;
            }
        }

        throw first!;
    }
}
