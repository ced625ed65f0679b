namespace RosSharp.RosBridgeClient.Internal;

using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>A service call sent from a socket, awaiting its <c>service_response</c>.</summary>
internal sealed class PendingCall
{
    public PendingCall(string service)
    {
        Service = service;
    }

    public string Service { get; }

    public TaskCompletionSource<IncomingMessage> Response { get; } = new(TaskCreationOptions.RunContinuationsAsynchronously);
}
