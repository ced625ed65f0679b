namespace RosSharp.Tests.Interop;

using RosSharp.RosBridgeClient;

/// <summary>The echo service's answer: the text, and how many UTF-8 bytes the answering side counted in it.</summary>
public sealed class EchoResponse : Message
{
    public const string RosMessageName = "rossharp_interop/srv/Echo";

    public string text { get; set; } = "";

    public int utf8_bytes { get; set; }
}
