namespace RosSharp.RosBridgeClient.Internal;

/// <summary>An empty request or response: the ping round trip, and the values of a service call this socket could not answer.</summary>
internal sealed class EmptyMessage : Message
{
    public const string RosMessageName = "std_srvs/Empty";
}
