namespace RosSharp.Tests.Interop;

using RosSharp.RosBridgeClient;

/// <summary>The request of the interop tests' echo service: a text to send back.</summary>
public sealed class EchoRequest : Message
{
    public const string RosMessageName = "rossharp_interop/srv/Echo";

    public string text { get; set; } = "";
}
