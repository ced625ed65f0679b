namespace RosSharp.Tests.Reliability;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;

/// <summary>A connect the caller gave up on, which websocket-sharp cannot interrupt, ending after the next connect has succeeded.</summary>
[TestKind(Kind.Integration)]
public class AbandonedConnectTests
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task A_websocket_sharp_connect_given_up_on_that_ends_later_closes_its_own_socket_not_the_connection_made_since()
    {
        var release = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        using var server = new SilentTcpServer(answerHandshake: true, firstHandshakeAfter: release.Task);
        var protocol = new WebSocketSharpProtocol(server.Uri);
        try
        {
            // The server holds the first handshake, so this connect can only end by its token.
            using (var giveUp = new CancellationTokenSource(TimeSpan.FromMilliseconds(200)))
            {
                await Assert.ThrowsAnyAsync<OperationCanceledException>(() => protocol.ConnectAsync(giveUp.Token));
            }

            await protocol.ConnectAsync(CancellationToken.None).WaitAsync(Bound);
            Assert.True(protocol.IsAlive);

            // The abandoned connect now completes, and its socket is disposed: that one ends.
            release.SetResult();
            // websocket-sharp waits out its WaitTime for the silent server's close frame, twice, before it lets go.
            await server.EndOf(0).WaitAsync(TimeSpan.FromSeconds(30));

            Assert.True(protocol.IsAlive, "The live connection was closed by the end of the abandoned connect.");
            Assert.False(server.EndOf(1).IsCompleted);
        }
        finally
        {
            await protocol.DisposeAsync();
        }
    }
}
