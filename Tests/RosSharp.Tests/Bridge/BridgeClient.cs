namespace RosSharp.Tests.Bridge;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>RosSockets connected to a test bridge, and a way to know the bridge has caught up with one.</summary>
internal static class BridgeClient
{
    public static async Task<RosSocket> ConnectAsync(Uri uri, SerializerEnum serializer = SerializerEnum.Microsoft)
    {
        var socket = new RosSocket(
            new WebSocketNetProtocol(uri),
            RosSocketOptions.Default with
            {
                Serializer = serializer == SerializerEnum.Newtonsoft_JSON ? NewtonsoftSerializer.Instance : MicrosoftSerializer.Instance,
                ServiceCallTimeout = Wait.Default,
            });
        await Wait.ForAsync(socket.ConnectAsync(), $"a connection to {uri}");
        return socket;
    }

    /// <summary>
    /// Returns once the bridge has processed everything <paramref name="socket"/> sent before:
    /// the bridge handles one connection's messages in order, and answers a call to a service
    /// nobody offers at once.
    /// </summary>
    public static async Task CaughtUpAsync(this RosSocket socket)
    {
        Task call = socket.CallServiceAsync<Probe, Probe>(Names.Unique("/nobody_offers"), new Probe());
        await Assert.ThrowsAsync<RosServiceException>(() => Wait.ForAsync(call, "the bridge to answer a probe"));
    }

    public sealed class Probe : Message
    {
        public const string RosMessageName = "std_srvs/Empty";
    }
}
