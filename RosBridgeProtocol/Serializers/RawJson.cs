namespace RosSharp.RosBridgeClient.Serializers;

using System;

/// <summary>
/// JSON text that serializers write verbatim and read without interpreting. A relay (the
/// embedded bridge) uses it to forward a <c>msg</c> it never needs to understand.
/// </summary>
public sealed class RawJson
{
    /// <summary>Wraps JSON text that is already valid.</summary>
    /// <param name="text">Compact JSON text of one value.</param>
    public RawJson(string text)
    {
        Text = text ?? throw new ArgumentNullException(nameof(text));
    }

    /// <summary>The JSON text.</summary>
    public string Text { get; }

    /// <inheritdoc />
    public override string ToString() => Text;
}
