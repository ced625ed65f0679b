namespace RosSharp.Bridge.Types;

using System;
using System.Buffers;
using System.Collections.Generic;
using System.Text.Json;
using RosSharp.MessageGeneration;

/// <summary>
/// The JSON a missing field gets, as a message rosbridge builds from a definition holds it: the
/// ROS 2 default value where the definition has one; otherwise false, zero, an empty string, a
/// zero time, a default message; a fixed array of that many defaults, any other array empty;
/// <c>uint8[]</c> and <c>char[]</c> as base64, the way rosbridge sends them.
/// </summary>
internal static class Defaults
{
    public static byte[] Of(FieldDefinition field, ValueShape element, bool binary)
    {
        FieldType type = field.Type;
        return Json(writer =>
        {
            if (type.Array == ArrayKind.None)
            {
                Value(writer, element, field.DefaultValue);
                return;
            }

            var items = field.DefaultValue as IReadOnlyList<object>;
            int count = items?.Count ?? (type.Array == ArrayKind.Fixed ? type.ArrayLength!.Value : 0);
            if (binary)
            {
                var bytes = new byte[count];
                for (int i = 0; i < count && items is not null; i++)
                {
                    bytes[i] = Convert.ToByte(items[i], System.Globalization.CultureInfo.InvariantCulture);
                }

                writer.WriteBase64StringValue(bytes);
                return;
            }

            writer.WriteStartArray();
            for (int i = 0; i < count; i++)
            {
                Value(writer, element, items?[i]);
            }

            writer.WriteEndArray();
        });
    }

    /// <summary>A whole message of defaults, from its fields' defaults.</summary>
    public static byte[] Message(IReadOnlyList<FieldShape> fields) => Json(writer =>
    {
        writer.WriteStartObject();
        foreach (FieldShape field in fields)
        {
            writer.WritePropertyName(field.EncodedName);
            writer.WriteRawValue(field.DefaultJson, skipInputValidation: true);
        }

        writer.WriteEndObject();
    });

    private static void Value(Utf8JsonWriter writer, ValueShape element, object? value)
    {
        switch (value)
        {
            case bool flag:
                writer.WriteBooleanValue(flag);
                return;
            case long integer:
                writer.WriteNumberValue(integer);
                return;
            case ulong integer:
                writer.WriteNumberValue(integer);
                return;
            case double number when double.IsFinite(number):
                writer.WriteNumberValue(number);
                return;
            case double:
                // JSON has no NaN or infinity; rosbridge sends such a float as null.
                writer.WriteNullValue();
                return;
            case string text:
                writer.WriteStringValue(text);
                return;
        }

        switch (element.Kind)
        {
            case ValueKind.Bool:
                writer.WriteBooleanValue(false);
                break;
            case ValueKind.String:
                writer.WriteStringValue("");
                break;
            case ValueKind.Float32:
            case ValueKind.Float64:
                writer.WriteNumberValue(0.0);
                break;
            case ValueKind.Ros1Time:
            case ValueKind.Ros1Duration:
                writer.WriteStartObject();
                writer.WriteNumber("secs", 0);
                writer.WriteNumber("nsecs", 0);
                writer.WriteEndObject();
                break;
            case ValueKind.Ros2Time:
            case ValueKind.Ros2Duration:
                writer.WriteStartObject();
                writer.WriteNumber("sec", 0);
                writer.WriteNumber("nanosec", 0);
                writer.WriteEndObject();
                break;
            case ValueKind.Message:
                writer.WriteRawValue(element.Message!.DefaultJson, skipInputValidation: true);
                break;
            default:
                writer.WriteNumberValue(0);
                break;
        }
    }

    private static byte[] Json(Action<Utf8JsonWriter> write)
    {
        var buffer = new ArrayBufferWriter<byte>();
        using (var writer = new Utf8JsonWriter(buffer))
        {
            write(writer);
        }

        return buffer.WrittenSpan.ToArray();
    }
}
