namespace RosSharp.Bridge;

using System;
using System.Buffers;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text.Encodings.Web;
using System.Text.Json;
using RosSharp.RosBridgeProtocol.Fragments;

/// <summary>
/// Cuts an outgoing message into <c>fragment</c> operations exactly as rosbridge's protocol.py
/// and fragmentation.py do, so clients meet here what they meet there: the series is named by the
/// message's own <c>id</c> (a string, or whatever JSON value the client gave it), or by the integer
/// <c>0</c> when it has none (a publish), and <c>total</c> is Python 3's float
/// <c>(len - 1) / size + 1</c>, written as <c>3.0</c> or <c>50.99</c>.
/// </summary>
internal static class FragmentWriter
{
    private static readonly JsonWriterOptions Options = new() { Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping };
    private static readonly byte[] NoId = "0"u8.ToArray();

    /// <summary>The fragments of <paramref name="json"/>, or <c>null</c> when it is no longer than <paramref name="size"/> characters and goes whole.</summary>
    public static List<byte[]>? Split(byte[] json, int size)
    {
        if (FragmentSlicer.SliceIfLonger(json, size) is not { } slices)
        {
            return null;
        }

        byte[] id = TopLevelId(json);
        long length = slices.Sum(slice => (long)slice.Length);
        long expected = (length + size - 1) / size;
        double total = slices.Count == expected ? ((length - 1) / (double)size) + 1 : slices.Count;
        string totalText = PythonFloat(total);
        var fragments = new List<byte[]>(slices.Count);
        var buffer = new ArrayBufferWriter<byte>();
        for (int num = 0; num < slices.Count; num++)
        {
            buffer.ResetWrittenCount();
            using (var writer = new Utf8JsonWriter(buffer, Options))
            {
                writer.WriteStartObject();
                writer.WriteString("op", "fragment");
                writer.WritePropertyName("id");
                writer.WriteRawValue(id, skipInputValidation: true);
                writer.WriteString("data", slices[num]);
                writer.WriteNumber("num", num);
                writer.WritePropertyName("total");
                writer.WriteRawValue(totalText, skipInputValidation: true);
                writer.WriteEndObject();
            }

            fragments.Add(buffer.WrittenSpan.ToArray());
        }

        return fragments;
    }

    /// <summary>Python's <c>repr</c> of a float in the range a count of slices takes: shortest round trip, with <c>.0</c> when whole.</summary>
    internal static string PythonFloat(double value)
    {
        string text = value.ToString("R", CultureInfo.InvariantCulture);
        return text.Contains('.', StringComparison.Ordinal) || text.Contains('E', StringComparison.Ordinal) ? text : text + ".0";
    }

    /// <summary>The raw JSON of the message's top-level <c>id</c> when it is a string or a number; else <c>0</c>, as fragmentation.py names a message without one.</summary>
    private static byte[] TopLevelId(byte[] json)
    {
        var reader = new Utf8JsonReader(json);
        if (!reader.Read() || reader.TokenType != JsonTokenType.StartObject)
        {
            return NoId;
        }

        while (reader.Read() && reader.TokenType == JsonTokenType.PropertyName)
        {
            bool isId = reader.ValueTextEquals("id"u8);
            reader.Read();
            if (isId && reader.TokenType is JsonTokenType.String or JsonTokenType.Number)
            {
                int start = (int)reader.TokenStartIndex;
                int end = (int)reader.BytesConsumed;
                return json[start..end];
            }

            reader.Skip();
        }

        return NoId;
    }
}
