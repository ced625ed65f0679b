namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;

/// <summary>One field of a <see cref="CborIncomingMessage"/>, still CBOR: decoded straight into the type asked for, else by the JSON route.</summary>
internal sealed class CborPayload : MessagePayload
{
    private readonly CborIncomingMessage owner;
    private readonly string name;
    private readonly ReadOnlyMemory<byte> value;

    public CborPayload(CborIncomingMessage owner, string field, ReadOnlyMemory<byte> value)
    {
        this.owner = owner;
        this.name = field;
        this.value = value;
    }

    public override FieldKind Kind => CborValue.KindOf(value);

    public override T Deserialize<T>() =>
        CborDecoders.TryRead(value, owner.IgnoreCase, out T decoded) ? NullFields.Checked(decoded) : Json.Deserialize<T>();

    public override string GetRawText() => Json.GetRawText();

    public override string? AsString() => CborValue.TryGetText(value, out string? text) ? text : Json.AsString();

    private MessagePayload Json => owner.Json.GetPayload(name)!;
}
