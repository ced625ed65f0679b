namespace RosSharp.Bridge.Types;

using System.Text.Json;
using RosSharp.MessageGeneration;

/// <summary>One field of a <see cref="MessageShape"/>: its element type, array kind and the JSON of its default.</summary>
internal sealed class FieldShape
{
    public FieldShape(string name, ValueShape element, ArrayKind array, int? length, bool binary, string typeText, byte[] defaultJson)
    {
        Name = name;
        EncodedName = JsonEncodedText.Encode(name);
        Element = element;
        Array = array;
        Length = length;
        Binary = binary;
        TypeText = typeText;
        DefaultJson = defaultJson;
    }

    public string Name { get; }

    public JsonEncodedText EncodedName { get; }

    public ValueShape Element { get; }

    public ArrayKind Array { get; }

    /// <summary>A fixed array's length or a bounded one's bound.</summary>
    public int? Length { get; }

    /// <summary>A <c>uint8</c>/<c>char</c> array rosbridge reads from base64 text as well as from a list.</summary>
    public bool Binary { get; }

    /// <summary>The field's type as the definition writes it, for refusals.</summary>
    public string TypeText { get; }

    /// <summary>The value a missing field gets: the definition's default, else zero, empty or a default message.</summary>
    public byte[] DefaultJson { get; }
}
