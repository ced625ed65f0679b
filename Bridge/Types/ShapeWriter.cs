namespace RosSharp.Bridge.Types;

using System;
using System.Buffers;
using System.Buffers.Text;
using System.Collections.Generic;
using System.Globalization;
using System.Runtime.InteropServices;
using System.Text;
using System.Text.Json;
using RosSharp.MessageGeneration;

/// <summary>
/// Checks one JSON message against its <see cref="MessageShape"/> as rosbridge's
/// <c>message_conversion.populate_instance</c> checks it, and writes it whole: the fields in
/// definition order, those given as sent, the missing ones at their defaults.
/// </summary>
/// <remarks>
/// What passes, as in rosbridge (both branches): a number for a float, an integer literal (no
/// fraction, no exponent) within the type's range for an integer, <c>true</c>/<c>false</c> for a
/// bool, a string for a string, a list for an array, base64 text or a list for
/// <c>uint8[]</c>/<c>char[]</c>, an object for a message or a time, <c>"now"</c> for a time;
/// Python's bare <c>NaN</c>, <c>Infinity</c>, <c>-Infinity</c> for a float (relayed as
/// <c>null</c>, <c>1e999</c>, <c>-1e999</c>).
/// Everything else — <c>null</c> anywhere, a float for an integer, a bool for a number — is
/// refused with the field's path.
/// </remarks>
internal sealed class ShapeWriter
{
    private static readonly ValueShape Int32 = new(ValueKind.Int32, "int32");
    private static readonly ValueShape UInt32 = new(ValueKind.UInt32, "uint32");
    private readonly MessageShape root;
    private readonly Utf8JsonWriter writer;
    private readonly List<object> path = new();

    private ShapeWriter(MessageShape root, Utf8JsonWriter writer)
    {
        this.root = root;
        this.writer = writer;
    }

    /// <summary>The message conformed to <paramref name="shape"/>, as compact JSON text.</summary>
    /// <exception cref="ConformanceException">It does not fit; the text names the field.</exception>
    public static string Write(MessageShape shape, JsonElement message) => Written(shape, writer => writer.Whole(shape, message));

    /// <summary>
    /// The message conformed to <paramref name="shape"/>, written as the next value of
    /// <paramref name="output"/> (made with <see cref="WriterOptions"/>): the publish path writes
    /// it straight into the frame it relays, in UTF-8, with no text in between.
    /// </summary>
    /// <exception cref="ConformanceException">It does not fit; the text names the field. What was written is then to be discarded.</exception>
    public static void WriteTo(Utf8JsonWriter output, MessageShape shape, JsonElement message) =>
        new ShapeWriter(shape, output).Whole(shape, message);

    /// <summary>How the writers this class writes into are made.</summary>
    // Escaped only where JSON needs it, as the rest of the bridge's output (MicrosoftSerializer)
    // and rosbridge's json.dumps write it: the default encoder's \u002B for every + of a base64
    // image made each reader unescape 1.4 MB before decoding it (a 1 MiB image took a subscriber
    // 20 ms instead of 1 ms, the cbor encoding 18 ms instead of 2).
    public static JsonWriterOptions WriterOptions { get; } = new()
    {
        SkipValidation = true,
        Encoder = System.Text.Encodings.Web.JavaScriptEncoder.UnsafeRelaxedJsonEscaping,
    };

    /// <summary>
    /// A request or goal from <c>args</c>, which rosbridge reads three ways: an object as the
    /// message, a list as the fields in definition order (extra items ignored), anything else as
    /// no fields at all.
    /// </summary>
    /// <exception cref="ConformanceException">It does not fit; the text names the field.</exception>
    public static string WriteArguments(MessageShape shape, JsonElement args) => Written(shape, writer =>
    {
        switch (args.ValueKind)
        {
            case JsonValueKind.Object:
                writer.Message(shape, args);
                break;
            case JsonValueKind.Array:
                var given = new JsonElement[shape.Fields.Count];
                var present = new bool[shape.Fields.Count];
                int index = 0;
                foreach (JsonElement item in args.EnumerateArray())
                {
                    if (index == given.Length)
                    {
                        break;
                    }

                    given[index] = item;
                    present[index++] = true;
                }

                writer.Fields(shape, given, present);
                break;
            default:
                writer.Fields(shape, new JsonElement[shape.Fields.Count], new bool[shape.Fields.Count]);
                break;
        }
    });

    private static string Written(MessageShape shape, Action<ShapeWriter> write)
    {
        var buffer = new ArrayBufferWriter<byte>();
        using (var writer = new Utf8JsonWriter(buffer, WriterOptions))
        {
            write(new ShapeWriter(shape, writer));
        }

        return Encoding.UTF8.GetString(buffer.WrittenSpan);
    }

    private void Whole(MessageShape shape, JsonElement message)
    {
        if (shape.AsTime is { } time)
        {
            Time(time, message);
            return;
        }

        if (message.ValueKind != JsonValueKind.Object)
        {
            throw new ConformanceException($"{shape.TypeName} is a message: it must be a JSON object, not {Found(message)}");
        }

        Message(shape, message);
    }

    private void Message(MessageShape shape, JsonElement value)
    {
        if (value.ValueKind != JsonValueKind.Object)
        {
            throw Mismatch($"a {shape.TypeName} object", value);
        }

        IReadOnlyList<FieldShape> fields = shape.Fields;
        var given = new JsonElement[fields.Count];
        var present = new bool[fields.Count];
        foreach (JsonProperty property in value.EnumerateObject())
        {
            if (!shape.TryGetField(property.Name, out int field))
            {
                path.Add(property.Name);
                throw new ConformanceException($"{root.TypeName} has no field '{Path()}'");
            }

            // A repeated name: the last one counts, as in Python's json.
            given[field] = property.Value;
            present[field] = true;
        }

        Fields(shape, given, present);
    }

    private void Fields(MessageShape shape, JsonElement[] given, bool[] present)
    {
        IReadOnlyList<FieldShape> fields = shape.Fields;
        writer.WriteStartObject();
        for (int i = 0; i < fields.Count; i++)
        {
            FieldShape field = fields[i];
            writer.WritePropertyName(field.EncodedName);
            if (present[i])
            {
                path.Add(field.Name);
                Field(field, given[i]);
                path.RemoveAt(path.Count - 1);
            }
            else if (shape.IsHeader && field.Name == "stamp")
            {
                Now(field.Element.Kind);
            }
            else
            {
                writer.WriteRawValue(field.DefaultJson, skipInputValidation: true);
            }
        }

        writer.WriteEndObject();
    }

    private void Field(FieldShape field, JsonElement value)
    {
        if (field.Array == ArrayKind.None)
        {
            Value(field.Element, value);
            return;
        }

        if (field.Binary && value.ValueKind == JsonValueKind.String)
        {
            Binary(field, value);
            return;
        }

        if (value.ValueKind != JsonValueKind.Array)
        {
            throw Mismatch($"a list ({field.TypeText})", value);
        }

        CheckLength(field, value.GetArrayLength());
        writer.WriteStartArray();
        int index = 0;
        foreach (JsonElement item in value.EnumerateArray())
        {
            path.Add(index++);
            Value(field.Element, item);
            path.RemoveAt(path.Count - 1);
        }

        writer.WriteEndArray();
    }

    /// <summary>
    /// base64 text for a <c>uint8[]</c>: checked without decoding (an image's data is large, and it
    /// goes on as text anyway), on its UTF-8 bytes as received and, unless it holds escapes
    /// (base64 needs none, but JSON allows <c>\/</c>), copied on as those bytes: no string of it is made.
    /// </summary>
    private void Binary(FieldShape field, JsonElement value)
    {
        ReadOnlySpan<byte> literal = JsonMarshal.GetRawUtf8Value(value);
        ReadOnlySpan<byte> text = literal[1..^1];
        bool plain = text.IndexOf((byte)'\\') < 0;
        int count;
        bool valid = plain ? IsBase64(text, out count) : Base64.IsValid(value.GetString()!, out count);
        if (!valid)
        {
            throw Mismatch($"base64 text or a list of {field.Element.RosName} ({field.TypeText})", value, "a string that is not base64");
        }

        CheckLength(field, count);
        if (plain)
        {
            writer.WriteRawValue(literal, skipInputValidation: true);
        }
        else
        {
            value.WriteTo(writer);
        }
    }

    /// <summary>
    /// <see cref="Base64.IsValid(ReadOnlySpan{byte}, out int)"/>, faster for large text: decoding
    /// into a pooled scratch buffer is vectorized, where the check walks byte by byte (a 1 MiB
    /// image: about 0.2 ms against 1 ms). Only text the decoder refuses is checked the slow way,
    /// which then has the last word.
    /// </summary>
    private static bool IsBase64(ReadOnlySpan<byte> text, out int count)
    {
        if (text.Length < 4096)
        {
            return Base64.IsValid(text, out count);
        }

        byte[] scratch = ArrayPool<byte>.Shared.Rent(Base64.GetMaxDecodedFromUtf8Length(text.Length));
        try
        {
            if (Base64.DecodeFromUtf8(text, scratch, out _, out count) == OperationStatus.Done)
            {
                return true;
            }
        }
        finally
        {
            ArrayPool<byte>.Shared.Return(scratch);
        }

        return Base64.IsValid(text, out count);
    }

    private void CheckLength(FieldShape field, int count)
    {
        if (field.Array == ArrayKind.Fixed && count != field.Length)
        {
            throw new ConformanceException($"{root.TypeName} needs exactly {field.Length} elements in field '{Path()}' ({field.TypeText}), but got {count}");
        }

        if (field.Array == ArrayKind.Bounded && count > field.Length)
        {
            throw new ConformanceException($"{root.TypeName} allows at most {field.Length} elements in field '{Path()}' ({field.TypeText}), but got {count}");
        }
    }

    private void Value(ValueShape shape, JsonElement value)
    {
        switch (shape.Kind)
        {
            case ValueKind.Bool:
                if (value.ValueKind is not (JsonValueKind.True or JsonValueKind.False))
                {
                    throw Mismatch("true or false (bool)", value);
                }

                break;
            case ValueKind.Int8:
                Integer(shape, value, sbyte.MinValue, sbyte.MaxValue);
                break;
            case ValueKind.UInt8:
                Integer(shape, value, byte.MinValue, byte.MaxValue);
                break;
            case ValueKind.Int16:
                Integer(shape, value, short.MinValue, short.MaxValue);
                break;
            case ValueKind.UInt16:
                Integer(shape, value, ushort.MinValue, ushort.MaxValue);
                break;
            case ValueKind.Int32:
                Integer(shape, value, int.MinValue, int.MaxValue);
                break;
            case ValueKind.UInt32:
                Integer(shape, value, uint.MinValue, uint.MaxValue);
                break;
            case ValueKind.Int64:
                Integer(shape, value, long.MinValue, long.MaxValue);
                break;
            case ValueKind.UInt64:
                if (value.ValueKind != JsonValueKind.Number || !value.TryGetUInt64(out _))
                {
                    throw Mismatch($"an integer from 0 to {ulong.MaxValue} (uint64)", value);
                }

                break;
            case ValueKind.Float32:
            case ValueKind.Float64:
                Float(shape, value);
                break;
            case ValueKind.String:
                if (value.ValueKind != JsonValueKind.String)
                {
                    throw Mismatch($"a string ({shape.RosName})", value);
                }

                if (shape.StringBound is int bound && CountCharacters(value.GetString()!) is int length && length > bound)
                {
                    throw new ConformanceException($"{root.TypeName} allows at most {bound} characters in field '{Path()}' ({shape.RosName}), but got {length}");
                }

                break;
            case ValueKind.Ros1Time:
            case ValueKind.Ros1Duration:
            case ValueKind.Ros2Time:
            case ValueKind.Ros2Duration:
                Time(shape, value);
                return;
            default:
                Message(shape.Message!, value);
                return;
        }

        value.WriteTo(writer);
    }

    private void Integer(ValueShape shape, JsonElement value, long min, long max)
    {
        if (value.ValueKind != JsonValueKind.Number || !value.TryGetInt64(out long number) || number < min || number > max)
        {
            throw Mismatch($"an integer from {min} to {max} ({shape.RosName})", value);
        }
    }

    private void Float(ValueShape shape, JsonElement value)
    {
        // An integer passes: rosbridge casts it to float. A number too large for a double
        // (1e999) is an infinity there, as Python's json reads it. A null is refused, as rosbridge
        // refuses it, unless the frame held the bare word NaN, which is what became that null: it
        // is relayed as null, as rosbridge writes a NaN.
        if (value.ValueKind == JsonValueKind.Null && NonFiniteFrame.NullIsNaN)
        {
            return;
        }

        if (value.ValueKind != JsonValueKind.Number)
        {
            throw Mismatch($"a number ({shape.RosName})", value);
        }

        if (!value.TryGetDouble(out double number))
        {
            number = double.Parse(value.GetRawText(), NumberStyles.Float, CultureInfo.InvariantCulture);
        }

        if (shape.Kind == ValueKind.Float32 && double.IsFinite(number) && Math.Abs(number) > float.MaxValue)
        {
            throw Mismatch($"a number within float32's range (±{float.MaxValue.ToString("R", CultureInfo.InvariantCulture)})", value);
        }
    }

    private void Time(ValueShape shape, JsonElement value)
    {
        bool ros1 = shape.Kind is ValueKind.Ros1Time or ValueKind.Ros1Duration;
        bool instant = shape.Kind is ValueKind.Ros1Time or ValueKind.Ros2Time;
        if (instant && value.ValueKind == JsonValueKind.String && value.ValueEquals("now"))
        {
            Now(shape.Kind);
            return;
        }

        string expected = ros1 ? "{secs, nsecs}" : "{sec, nanosec}";
        if (value.ValueKind != JsonValueKind.Object)
        {
            throw Mismatch($"an object {expected}{(instant ? " or \"now\"" : "")} ({shape.RosName})", value);
        }

        // ROS 1 time is two uint32 (genpy packs '<2I'), duration two int32; ROS 2's are int32 sec and uint32 nanosec.
        ValueShape seconds = ros1 && instant ? UInt32 : Int32;
        ValueShape nanoseconds = ros1 && !instant ? Int32 : UInt32;
        JsonElement? secs = null;
        JsonElement? nsecs = null;
        foreach (JsonProperty property in value.EnumerateObject())
        {
            // rosbridge's ROS 2 branch reads sec or else secs, nanosec or else nsecs; ROS 1 only secs and nsecs.
            switch (property.Name)
            {
                case "secs" when ros1 || secs is null:
                case "sec" when !ros1:
                    secs = property.Value;
                    break;
                case "nsecs" when ros1 || nsecs is null:
                case "nanosec" when !ros1:
                    nsecs = property.Value;
                    break;
                case "secs" or "nsecs":
                    break;
                default:
                    path.Add(property.Name);
                    throw new ConformanceException($"{root.TypeName} has no field '{Path()}' ({shape.RosName} is {expected})");
            }
        }

        writer.WriteStartObject();
        writer.WritePropertyName(ros1 ? "secs" : "sec");
        TimePart(seconds, secs, ros1 ? "secs" : "sec");
        writer.WritePropertyName(ros1 ? "nsecs" : "nanosec");
        TimePart(nanoseconds, nsecs, ros1 ? "nsecs" : "nanosec");
        writer.WriteEndObject();
    }

    private void TimePart(ValueShape shape, JsonElement? value, string name)
    {
        if (value is not { } given)
        {
            writer.WriteNumberValue(0);
            return;
        }

        path.Add(name);
        Value(shape, given);
        path.RemoveAt(path.Count - 1);
    }

    private void Now(ValueKind kind)
    {
        long ticks = DateTimeOffset.UtcNow.UtcTicks - DateTimeOffset.UnixEpoch.UtcTicks;
        bool ros1 = kind is ValueKind.Ros1Time or ValueKind.Ros1Duration;
        writer.WriteStartObject();
        writer.WriteNumber(ros1 ? "secs" : "sec", ticks / TimeSpan.TicksPerSecond);
        writer.WriteNumber(ros1 ? "nsecs" : "nanosec", ticks % TimeSpan.TicksPerSecond * 100);
        writer.WriteEndObject();
    }

    private static int CountCharacters(string text)
    {
        int count = 0;
        foreach (Rune _ in text.EnumerateRunes())
        {
            count++;
        }

        return count;
    }

    private ConformanceException Mismatch(string expected, JsonElement value, string? found = null) =>
        new($"{root.TypeName} needs {expected}{(path.Count == 0 ? "" : $" for field '{Path()}'")}, but got {found ?? Found(value)}");

    private string Path()
    {
        var text = new StringBuilder();
        foreach (object segment in path)
        {
            if (segment is int index)
            {
                text.Append('[').Append(index.ToString(CultureInfo.InvariantCulture)).Append(']');
            }
            else
            {
                if (text.Length > 0)
                {
                    text.Append('.');
                }

                text.Append((string)segment);
            }
        }

        return text.ToString();
    }

    private static string Found(JsonElement value)
    {
        switch (value.ValueKind)
        {
            case JsonValueKind.Number:
                string number = value.GetRawText();
                return "the number " + (number.Length > 40 ? number[..40] + "…" : number);
            case JsonValueKind.String:
                string text = value.GetString()!;
                return "the string \"" + (text.Length > 40 ? text[..40] + "…" : text) + "\"";
            case JsonValueKind.True:
            case JsonValueKind.False:
                return "the boolean " + value.GetRawText();
            case JsonValueKind.Null:
                return "null";
            case JsonValueKind.Array:
                return $"a list of {value.GetArrayLength()}";
            default:
                return "an object";
        }
    }
}
