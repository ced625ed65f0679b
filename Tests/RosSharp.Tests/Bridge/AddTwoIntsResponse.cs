namespace RosSharp.Tests.Bridge;

using RosSharp.RosBridgeClient;

/// <summary>The response of <c>example_interfaces/srv/AddTwoInts</c>.</summary>
public sealed class AddTwoIntsResponse : Message
{
    public const string RosMessageName = "example_interfaces/srv/AddTwoInts";

    public long sum { get; set; }
}
