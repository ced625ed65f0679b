namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Collections.Generic;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

/// <summary>
/// A received envelope: its fields as found by <see cref="EnvelopeScan"/> (objects and arrays
/// kept as bytes), or, for what only Newtonsoft reads (Python's bare NaN), the whole token tree.
/// </summary>
internal sealed class NewtonsoftIncomingMessage : IncomingMessage
{
    private readonly JObject? root;
    private readonly Dictionary<string, NewtonsoftPayload>? fields;
    private readonly ReadOnlyMemory<byte> frame;

    public NewtonsoftIncomingMessage(JObject root)
    {
        this.root = root;
    }

    /// <summary>The scanned <paramref name="fields"/> of <paramref name="frame"/>, which must stay unchanged while the message is used.</summary>
    public NewtonsoftIncomingMessage(Dictionary<string, NewtonsoftPayload> fields, ReadOnlyMemory<byte> frame)
    {
        this.fields = fields;
        this.frame = frame;
    }

    public override FieldKind KindOf(string field) => Field(field)?.Kind ?? FieldKind.Missing;

    public override string? GetString(string field) =>
        Token(field) is { Type: JTokenType.String } value ? (string?)value : null;

    public override bool? GetBoolean(string field) =>
        Token(field) is { Type: JTokenType.Boolean } value ? (bool)value : null;

    // An integer literal only (no fraction, no exponent), as System.Text.Json's TryGetInt64 reads
    // it; beyond long, Newtonsoft holds a BigInteger, which does not fit either.
    public override long? GetInt64(string field) =>
        Token(field) is JValue { Type: JTokenType.Integer, Value: long number } ? number : null;

    public override double? GetDouble(string field) =>
        Token(field) is { Type: JTokenType.Integer or JTokenType.Float } value ? (double)value : null;

    public override MessagePayload? GetPayload(string field) => Field(field);

    public override string GetRawText() => (root ?? NewtonsoftSerializer.ReadTree(frame)).ToString(Formatting.None);

    private NewtonsoftPayload? Field(string field)
    {
        if (root is not null)
        {
            return root.TryGetValue(field, out JToken? value) ? new NewtonsoftPayload(value) : null;
        }

        return fields!.TryGetValue(field, out NewtonsoftPayload? payload) ? payload : null;
    }

    private JToken? Token(string field) => root is not null ? (root.TryGetValue(field, out JToken? value) ? value : null) : Field(field)?.Token;
}
