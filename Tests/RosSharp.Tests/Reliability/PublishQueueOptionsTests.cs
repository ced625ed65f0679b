namespace RosSharp.Tests.Reliability;

using System;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using Xunit;

/// <summary>Publish queue options a socket refuses when it is made, before anything connects.</summary>
[TestKind(Kind.Unit)]
public class PublishQueueOptionsTests
{
    [Fact]
    public void Options_with_no_room_or_a_negative_wait_are_refused_with_a_clear_message()
    {
        var uri = new Uri("ws://127.0.0.1:9/");
        var noRoom = Assert.Throws<ArgumentException>(() => new RosSocket(new WebSocketNetProtocol(uri), RosSocketOptions.Default with { AutoConnect = false, MaxQueuedPublishBytes = 0 }));
        var negative = Assert.Throws<ArgumentException>(() => new RosSocket(new WebSocketNetProtocol(uri), RosSocketOptions.Default with { AutoConnect = false, PublishWaitWhenFull = TimeSpan.FromSeconds(-1) }));

        Assert.Contains("MaxQueuedPublishBytes", noRoom.Message, StringComparison.Ordinal);
        Assert.Contains("PublishWaitWhenFull", negative.Message, StringComparison.Ordinal);
    }
}
