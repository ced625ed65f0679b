namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;
using System.Formats.Cbor;
using System.Text;

/// <summary>One settable member of a message class: its name as UTF-8, to match CBOR keys without making strings, and how to read and set it.</summary>
internal abstract class MemberDecoder
{
    protected MemberDecoder(string name)
    {
        Name = name;
        Utf8Name = Encoding.UTF8.GetBytes(name);
    }

    public string Name { get; }

    public byte[] Utf8Name { get; }

    /// <summary>Reads the next item into the member of <paramref name="target"/>.</summary>
    public abstract void Read(object target, CborReader reader, bool ignoreCase, int depth);
}

/// <summary>A member of type <typeparamref name="TValue"/> declared on <typeparamref name="TTarget"/>.</summary>
internal sealed class MemberDecoder<TTarget, TValue> : MemberDecoder
{
    private readonly Action<TTarget, TValue> set;
    private readonly CborDecoder<TValue> value;

    public MemberDecoder(string name, Action<TTarget, TValue> set, CborDecoder<TValue> value)
        : base(name)
    {
        this.set = set;
        this.value = value;
    }

    public override void Read(object target, CborReader reader, bool ignoreCase, int depth) =>
        set((TTarget)target, value.Read(reader, ignoreCase, depth));
}
