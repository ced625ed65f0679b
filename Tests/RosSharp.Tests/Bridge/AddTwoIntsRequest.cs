namespace RosSharp.Tests.Bridge;

using RosSharp.RosBridgeClient;

/// <summary>A request of the <c>example_interfaces/srv/AddTwoInts</c> shape, for service relay tests.</summary>
public sealed class AddTwoIntsRequest : Message
{
    public const string RosMessageName = "example_interfaces/srv/AddTwoInts";

    public long a { get; set; }

    public long b { get; set; }
}
