namespace RosSharp.Tests.Reliability;

using System;
using RosSharp.RosBridgeClient;
using Xunit;

/// <summary>Keep-alive options a socket refuses when it is made, before anything connects.</summary>
[TestKind(Kind.Unit)]
public class KeepAliveOptionsTests
{
    [Fact]
    public void A_keep_alive_of_zero_is_refused()
    {
        var options = RosSocketOptions.Default with { AutoConnect = false, KeepAlive = new KeepAliveOptions { Interval = TimeSpan.Zero } };

        Assert.Throws<ArgumentException>(() => new RosSocket(new RosSharp.RosBridgeClient.Protocols.WebSocketNetProtocol(new Uri("ws://127.0.0.1:1/")), options));
    }
}
