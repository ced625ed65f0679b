namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>fragment</c> operation: one slice of a message too large to send whole.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class FragmentMessage
{
    /// <summary>The operation's name on the wire, <c>fragment</c>.</summary>
    public string op => "fragment";

    /// <summary>Names the fragmented message.</summary>
    public string id { get; set; } = "";

    /// <summary>This slice of the message's JSON text.</summary>
    public string data { get; set; } = "";

    /// <summary>The slice's position, from 0.</summary>
    public int num { get; set; }

    /// <summary>How many slices there are.</summary>
    public int total { get; set; }
}
#pragma warning restore CA1707, IDE1006
