namespace RosSharp.RosBridgeClient.Internal;

/// <summary>An empty request or response, for the ping round trip.</summary>
internal sealed class EmptyMessage : Message
{
    public const string RosMessageName = "std_srvs/Empty";
}
