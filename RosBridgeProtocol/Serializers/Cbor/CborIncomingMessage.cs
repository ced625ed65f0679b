namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;
using System.Collections.Generic;
using System.Formats.Cbor;
using System.Threading;
using RosSharp.RosBridgeProtocol.Compression;

/// <summary>
/// A binary frame from rosbridge (<c>compression: "cbor"</c> or <c>"cbor-raw"</c>) read as an
/// envelope without turning it into JSON: the top-level fields are located once, scalars read
/// where they lie, and each payload decoded straight into its type by <see cref="CborDecoders"/>.
/// What the direct reading does not cover falls back to the JSON route — the frame converted by
/// <see cref="CborToJson"/> and parsed by the socket's serializer, once, on first need — so every
/// answer is the one that route gives, but for NaN and ±Infinity, which the direct reading keeps.
/// </summary>
internal sealed class CborIncomingMessage : IncomingMessage
{
    private readonly ReadOnlyMemory<byte> frame;
    private readonly ISerializer serializer;
    private readonly (string Name, ReadOnlyMemory<byte> Value)[] fields;
    private IncomingMessage? json;

    private CborIncomingMessage(ReadOnlyMemory<byte> frame, ISerializer serializer, bool ignoreCase, (string, ReadOnlyMemory<byte>)[] fields)
    {
        this.frame = frame;
        this.serializer = serializer;
        IgnoreCase = ignoreCase;
        this.fields = fields;
    }

    /// <summary>Whether member names also match case-insensitively (Newtonsoft's rule).</summary>
    public bool IgnoreCase { get; }

    /// <summary>
    /// The envelope of <paramref name="frame"/>, a CBOR map checked whole first, so that a frame
    /// the JSON route would refuse is refused here, at once, not when a handler reads it.
    /// </summary>
    /// <param name="frame">The whole binary frame.</param>
    /// <param name="serializer">Parses the frame's JSON form where the direct reading does not decide.</param>
    /// <param name="ignoreCase">Newtonsoft's matching of member names (exact first, then any case).</param>
    /// <exception cref="FormatException">The frame is not one well-formed CBOR map that JSON can express.</exception>
    public static CborIncomingMessage Read(ReadOnlyMemory<byte> frame, ISerializer serializer, bool ignoreCase)
    {
        CborToJson.Check(frame);
        var reader = new CborReader(frame, CborConformanceMode.Lax);
        var fields = new List<(string, ReadOnlyMemory<byte>)>(reader.ReadStartMap() ?? 4);
        while (reader.PeekState() != CborReaderState.EndMap)
        {
            string name = reader.ReadTextString();
            int start = frame.Length - reader.BytesRemaining;
            reader.SkipValue();
            fields.Add((name, frame.Slice(start, frame.Length - reader.BytesRemaining - start)));
        }

        return new CborIncomingMessage(frame, serializer, ignoreCase, fields.ToArray());
    }

    /// <summary>The same frame on the JSON route, made on first need.</summary>
    internal IncomingMessage Json => LazyInitializer.EnsureInitialized(ref json, () => serializer.Parse(CborToJson.Convert(frame)))!;

    public override FieldKind KindOf(string field) => Find(field) is { } value ? CborValue.KindOf(value) : FieldKind.Missing;

    public override string? GetString(string field) => Find(field) switch
    {
        null => null,
        { } value when CborValue.TryGetText(value, out string? text) => text,
        { } value when CborValue.KindOf(value) != FieldKind.String => null,
        _ => Json.GetString(field), // a byte string: base64 text on the JSON route
    };

    public override bool? GetBoolean(string field) => Find(field) is { } value ? CborValue.GetBoolean(value) : null;

    public override long? GetInt64(string field) => Find(field) switch
    {
        null => null,
        { } value when CborValue.TryGetInteger(value, out long number) => number,
        _ => Json.GetInt64(field),
    };

    public override double? GetDouble(string field) => Find(field) switch
    {
        null => null,
        { } value when CborValue.TryGetDouble(value, out double number) => number,
        _ => Json.GetDouble(field),
    };

    public override MessagePayload? GetPayload(string field) => Find(field) is { } value ? new CborPayload(this, field, value) : null;

    public override string GetRawText() => Json.GetRawText();

    // The last of repeated keys, as both serializers keep it.
    private ReadOnlyMemory<byte>? Find(string field)
    {
        for (int i = fields.Length - 1; i >= 0; i--)
        {
            if (string.Equals(fields[i].Name, field, StringComparison.Ordinal))
            {
                return fields[i].Value;
            }
        }

        return null;
    }
}
