namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;

/// <summary>
/// One field of a received envelope: a scalar as its token, or an object or array as its UTF-8
/// bytes in the frame, which Newtonsoft reads straight into the consumer's type (no token tree,
/// no whole-message string: a megabyte image's base64 is not held as text twice over).
/// </summary>
internal sealed class NewtonsoftPayload : MessagePayload
{
    private readonly JToken? token;
    private readonly ReadOnlyMemory<byte> utf8;
    private readonly FieldKind kind;

    public NewtonsoftPayload(JToken token)
    {
        this.token = token;
        kind = KindOf(token);
    }

    /// <summary>An object or an array (<paramref name="kind"/>) as its bytes, which must stay unchanged while the payload is used.</summary>
    public NewtonsoftPayload(ReadOnlyMemory<byte> utf8, FieldKind kind)
    {
        this.utf8 = utf8;
        this.kind = kind;
    }

    public override FieldKind Kind => kind;

    /// <summary>The value's token when it was read as one (every scalar); <c>null</c> for an object or array kept as bytes.</summary>
    public JToken? Token => token;

    public override T Deserialize<T>() => token is null ? NewtonsoftSerializer.ReadPayload<T>(utf8) : NewtonsoftSerializer.ToObject<T>(token);

    // Newtonsoft's compact form, as it was when the whole envelope was a token tree.
    public override string GetRawText() => (token ?? NewtonsoftSerializer.ReadTree(utf8)).ToString(Formatting.None);

    public override string? AsString() => token?.Type == JTokenType.String ? (string?)token : null;

    internal static FieldKind KindOf(JToken value) => value.Type switch
    {
        JTokenType.Null or JTokenType.Undefined => FieldKind.Null,
        JTokenType.String => FieldKind.String,
        JTokenType.Integer or JTokenType.Float => FieldKind.Number,
        JTokenType.Boolean => FieldKind.Boolean,
        JTokenType.Object => FieldKind.Object,
        JTokenType.Array => FieldKind.Array,
        _ => FieldKind.Missing,
    };
}
