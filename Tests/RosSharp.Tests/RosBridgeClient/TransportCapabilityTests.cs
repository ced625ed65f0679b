namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Runtime.InteropServices;
using System.Text;
using System.Text.Json;
using System.Threading;
using System.Threading.Channels;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

/// <summary>
/// A user's own transport gets what the built-in ones get by implementing the optional
/// capability interfaces beside <see cref="IProtocol"/>: the socket decides by interface, never
/// by the transport's type. One that implements none still works as a plain transport.
/// </summary>
[TestKind(Kind.Unit)]
public class TransportCapabilityTests
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);

    [Fact]
    public async Task A_users_bounded_receiver_is_given_the_sockets_size_limit_and_its_skips_are_logged()
    {
        var logged = new ConcurrentQueue<string>();
        var transport = new BoundedTransport();
        await using var socket = new RosSocket(transport, RosSocketOptions.Default with { AutoConnect = false, MaxMessageSize = 4321, Log = logged.Enqueue });

        Assert.Equal(4321, transport.MaxBytes);
        transport.Skipped!("a message of 9999 bytes");
        Assert.Contains(logged, line => line.Contains("a message of 9999 bytes", StringComparison.Ordinal));
    }

    [Fact]
    public async Task A_transport_without_capabilities_still_delivers_and_sends_as_a_plain_transport()
    {
        var transport = new ScriptedTransport();
        await using var socket = new RosSocket(transport, RosSocketOptions.Default with { AutoConnect = false });
        await socket.ConnectAsync().WaitAsync(Bound);
        var received = new TaskCompletionSource<string>(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.Subscribe<Std.String>("/plain", m => received.TrySetResult(m.data));
        await Poll.UntilAsync(() => transport.SentOps.Contains("subscribe"), "the subscription to be sent", Bound);

        transport.Deliver("{\"op\":\"publish\",\"topic\":\"/plain\",\"msg\":{\"data\":\"" + new string('x', 10_000) + "\"}}");

        Assert.Equal(10_000, (await received.Task.WaitAsync(Bound)).Length);
    }

    [Fact]
    public async Task A_users_close_report_of_a_server_going_away_after_the_auth_makes_a_reconnect_not_a_refusal()
    {
        var transport = new ReportingTransport { CloseAfterAuth = 1001 };
        await using RosSocket socket = Authenticating(transport);

        await socket.ConnectAsync().WaitAsync(Bound);

        await Poll.UntilAsync(() => transport.Connects >= 2, "the socket to reconnect", Bound);
        Assert.Null(socket.CloseReason);
    }

    [Fact]
    public async Task A_users_close_report_of_a_policy_close_after_the_auth_is_a_refusal()
    {
        var transport = new ReportingTransport { CloseAfterAuth = 1008 };
        await using RosSocket socket = Authenticating(transport);

        await socket.ConnectAsync().WaitAsync(Bound);

        await socket.Completion.WaitAsync(Bound);
        Assert.Contains("refused the authentication", socket.CloseReason?.Message, StringComparison.Ordinal);
        Assert.Equal(1, transport.Connects);
    }

    [Fact]
    public async Task A_report_of_1000_with_no_reason_after_the_auth_is_a_refusal_as_ClientWebSocket_reports_rosbridges_statusless_close()
    {
        // rosbridge's ROS 1 server closes at a refused auth with an empty close frame, which
        // ClientWebSocket reports as 1000 and no reason; the real bridge's lane checks it end to end.
        var transport = new ReportingTransport { CloseAfterAuth = 1000 };
        await using RosSocket socket = Authenticating(transport);

        await socket.ConnectAsync().WaitAsync(Bound);

        await socket.Completion.WaitAsync(Bound);
        Assert.Contains("refused the authentication", socket.CloseReason?.Message, StringComparison.Ordinal);
        Assert.Equal(1, transport.Connects);
    }

    [Fact]
    public async Task A_report_of_1000_with_a_reason_after_the_auth_is_a_lost_connection_and_the_socket_reconnects()
    {
        var transport = new ReportingTransport { CloseAfterAuth = 1000, LastCloseReason = "shutting down" };
        await using RosSocket socket = Authenticating(transport);

        await socket.ConnectAsync().WaitAsync(Bound);

        await Poll.UntilAsync(() => transport.Connects >= 2, "the socket to reconnect", Bound);
        Assert.Null(socket.CloseReason);
    }

    [Fact]
    public async Task Without_a_close_report_a_close_after_the_auth_is_taken_for_a_refusal_as_before()
    {
        var transport = new ScriptedTransport { CloseAfterAuth = 1001 };
        await using RosSocket socket = Authenticating(transport);

        await socket.ConnectAsync().WaitAsync(Bound);

        await socket.Completion.WaitAsync(Bound);
        Assert.Contains("refused the authentication", socket.CloseReason?.Message, StringComparison.Ordinal);
        Assert.Equal(1, transport.Connects);
    }

    [Fact]
    public async Task A_transport_that_does_not_say_it_lets_go_of_sent_bytes_may_keep_them_and_they_stay_intact()
    {
        var transport = new ScriptedTransport();
        List<(ReadOnlyMemory<byte> Bytes, string Text)> kept = await PublishManyAsync(transport);

        Assert.All(kept, sent => Assert.Equal(sent.Text, Encoding.UTF8.GetString(sent.Bytes.Span)));
        Assert.All(kept, sent => Assert.True(MemoryMarshal.TryGetArray(sent.Bytes, out ArraySegment<byte> array) && array.Offset == 0 && array.Count == array.Array!.Length));
    }

    [Fact]
    public async Task A_non_retaining_transport_is_sent_publishes_in_pooled_arrays()
    {
        var transport = new NonRetainingTransport();
        List<(ReadOnlyMemory<byte> Bytes, string Text)> kept = await PublishManyAsync(transport);

        // Rented arrays are a power of two long, so nearly every publish is shorter than its array.
        Assert.Contains(kept, sent => MemoryMarshal.TryGetArray(sent.Bytes, out ArraySegment<byte> array) && array.Count < array.Array!.Length);
    }

    private static RosSocket Authenticating(ScriptedTransport transport) =>
        new(transport, RosSocketOptions.Default with
        {
            AutoConnect = false,
            Authenticate = () => RosAuthentication.Create("secret", "client", "bridge", "user", TimeSpan.FromMinutes(1)),
            Reconnect = ReconnectOptions.On with { InitialDelay = TimeSpan.FromMilliseconds(20), MaxDelay = TimeSpan.FromMilliseconds(200) },
        });

    /// <summary>Publishes messages of varied lengths and returns every publish the transport was given, as given and as it read then.</summary>
    private static async Task<List<(ReadOnlyMemory<byte> Bytes, string Text)>> PublishManyAsync(ScriptedTransport transport)
    {
        const int Count = 200;
        await using (var socket = new RosSocket(transport, RosSocketOptions.Default with { AutoConnect = false }))
        {
            await socket.ConnectAsync().WaitAsync(Bound);
            string publication = socket.Advertise<Std.String>("/kept");
            for (int i = 0; i < Count; i++)
            {
                await socket.PublishAsync(publication, new Std.String { data = new string((char)('a' + (i % 26)), 100 + (i * 37 % 900)) });
            }

            await Poll.UntilAsync(() => transport.Publishes.Count == Count, "every publish to be sent", Bound);
        }

        return transport.Publishes.ToList();
    }

    /// <summary>
    /// A user's transport over no network: it records what the socket sends, hands over what the
    /// test delivers, answers every service call (the socket's ping after an <c>auth</c>) with a
    /// failure, and on its first connection may end right after the <c>auth</c>.
    /// </summary>
    private class ScriptedTransport : IProtocol
    {
        private Channel<byte[]?> incoming = Channel.CreateUnbounded<byte[]?>();
        private int connects;
        private volatile bool alive;

        /// <summary>On the first connection, the close status to end it with once the message after the <c>auth</c> arrives; <c>null</c> never.</summary>
        public int? CloseAfterAuth { get; init; }

        public ConcurrentQueue<string> SentOps { get; } = new();

        public ConcurrentQueue<(ReadOnlyMemory<byte> Bytes, string Text)> Publishes { get; } = new();

        public int Connects => Volatile.Read(ref connects);

        public Uri Uri { get; } = new("ws://127.0.0.1:9/");

        public bool IsAlive => alive;

        /// <summary>The close status of the connection's end, for the subclass that reports it.</summary>
        protected int? EndStatus { get; private set; }

        public Task ConnectAsync(CancellationToken cancellationToken)
        {
            incoming = Channel.CreateUnbounded<byte[]?>();
            EndStatus = null;
            Interlocked.Increment(ref connects);
            alive = true;
            return Task.CompletedTask;
        }

        public void Deliver(string json) => incoming.Writer.TryWrite(Encoding.UTF8.GetBytes(json));

        public Task SendAsync(ReadOnlyMemory<byte> utf8Text, CancellationToken cancellationToken)
        {
            string text = Encoding.UTF8.GetString(utf8Text.Span);
            using JsonDocument document = JsonDocument.Parse(text);
            string op = document.RootElement.GetProperty("op").GetString()!;
            SentOps.Enqueue(op);
            if (op == "publish")
            {
                // Kept as given: a transport that keeps what it is sent.
                Publishes.Enqueue((utf8Text, text));
            }

            bool afterAuth = SentOps.Contains("auth") && op != "auth";
            if (afterAuth && Connects == 1 && CloseAfterAuth is { } status)
            {
                EndStatus = status;
                alive = false;
                incoming.Writer.TryWrite(null);
            }
            else if (op == "call_service")
            {
                string id = document.RootElement.GetProperty("id").GetString()!;
                string service = document.RootElement.GetProperty("service").GetString()!;
                Deliver($"{{\"op\":\"service_response\",\"id\":\"{id}\",\"service\":\"{service}\",\"values\":\"no such service\",\"result\":false}}");
            }

            return Task.CompletedTask;
        }

        public async Task<byte[]?> ReceiveAsync(CancellationToken cancellationToken)
        {
            try
            {
                return await incoming.Reader.ReadAsync(cancellationToken);
            }
            catch (ChannelClosedException)
            {
                return null;
            }
        }

        public Task CloseAsync(CancellationToken cancellationToken)
        {
            alive = false;
            incoming.Writer.TryComplete();
            return Task.CompletedTask;
        }

        public ValueTask DisposeAsync()
        {
            incoming.Writer.TryComplete();
            return default;
        }
    }

    private sealed class BoundedTransport : ScriptedTransport, IBoundedReceiver
    {
        public long MaxBytes { get; private set; }

        public Action<string>? Skipped { get; private set; }

        public void Limit(long maxBytes, Action<string> skipped)
        {
            MaxBytes = maxBytes;
            Skipped = skipped;
        }
    }

    private sealed class ReportingTransport : ScriptedTransport, IServerCloseReport
    {
        public int? LastCloseStatus => EndStatus;

        public string? LastCloseReason { get; init; }
    }

    private sealed class NonRetainingTransport : ScriptedTransport, INonRetainingSender
    {
    }
}
