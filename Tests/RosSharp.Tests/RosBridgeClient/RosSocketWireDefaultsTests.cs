namespace RosSharp.Tests.RosBridgeClient;

extern alias ros2;

using System.Collections.Concurrent;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;
using M2 = ros2::RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// The frames a socket sends by default, as a real rosbridge_server reads them: seen by a
/// <see cref="LoopbackBridge"/>, which records every frame over a real loopback WebSocket.
/// </summary>
[TestKind(Kind.Integration)]
public class RosSocketWireDefaultsTests : LoopbackSocketTest
{
    public RosSocketWireDefaultsTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Defaults_leave_the_publisher_queue_to_the_bridge_and_ask_for_every_message(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/defaults");

        string byDefault = socket.Advertise<M.Std.String>(topic);
        string sized = socket.Advertise<M.Std.String>(topic + "_sized", queueSize: 5);
        string subscription = socket.Subscribe<M.Std.String>(topic, _ => { });
        await bridge.WaitForOpAsync("subscribe", m => m.GetProperty("id").GetString() == subscription, Bound);

        // rosbridge_server makes the advertisement's queue_size the ROS publisher's queue (100 when
        // absent); queue_size 1 lost a quarter of a 5,000-message burst on the real bridge.
        JsonElement advertise = bridge.ReceivedOps("advertise").Single(m => m.GetProperty("id").GetString() == byDefault);
        Assert.False(advertise.TryGetProperty("queue_size", out _), advertise.GetRawText());
        JsonElement asked = bridge.ReceivedOps("advertise").Single(m => m.GetProperty("id").GetString() == sized);
        Assert.Equal(5, asked.GetProperty("queue_size").GetInt32());
        // queue_length 1 or more makes the real bridge drop all but that many during a burst; 0 keeps all.
        JsonElement subscribe = bridge.ReceivedOps("subscribe").Single();
        Assert.Equal(0, subscribe.GetProperty("queue_length").GetInt32());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Unadvertise_names_the_advertisement_by_the_id_it_was_made_under(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/withdrawn");
        string id = socket.Advertise<M.Std.String>(topic);

        socket.Unadvertise(id);

        // The real bridge removes only the advertisement whose id matches; a fresh id would leave it.
        JsonElement unadvertise = await bridge.WaitForOpAsync("unadvertise", timeout: Bound);
        Assert.Equal(id, unadvertise.GetProperty("id").GetString());
        Assert.Equal(topic, unadvertise.GetProperty("topic").GetString());
    }

    [Fact]
    public async Task A_ros_sharp_style_subscribe_with_every_argument_compiles_sends_them_and_delivers()
    {
        await using LoopbackSession session = await StartAsync("net");
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/ros_sharp_style");
        var received = new ConcurrentQueue<string>();

        // ROS#'s own positional call, ensureThreadSafety included.
        string id = socket.Subscribe<M.Std.String>(topic, m => received.Enqueue(m.data), 0, 1, int.MaxValue, "none", true);

        JsonElement subscribe = await bridge.WaitForOpAsync("subscribe", timeout: Bound);
        Assert.Equal(id, subscribe.GetProperty("id").GetString());
        Assert.Equal(1, subscribe.GetProperty("queue_length").GetInt32());
        Assert.Equal(0, subscribe.GetProperty("throttle_rate").GetInt32());
        Assert.False(subscribe.TryGetProperty("fragment_size", out _));
        for (int n = 0; n < 3; n++)
        {
            await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = $"m{n}" } }));
        }

        await Poll.UntilAsync(() => received.Count == 3, "three messages to reach the handler", Bound);
        Assert.Equal(new[] { "m0", "m1", "m2" }, received.ToArray());
    }

    [Fact]
    public async Task Two_sockets_using_the_same_names_mint_different_ids_for_every_operation()
    {
        await using LoopbackSession session = await StartAsync("net");
        (LoopbackBridge bridge, RosSocket first) = session;
        bridge.OnText = async (connection, text) =>
        {
            using var document = JsonDocument.Parse(text);
            JsonElement message = document.RootElement;
            if (message.GetProperty("op").GetString() == "call_service")
            {
                await connection.SendAsync(LoopbackBridge.ToJson(new { op = "service_response", id = message.GetProperty("id").GetString(), service = message.GetProperty("service").GetString(), values = new { data = "ok" }, result = true }));
            }
        };
        await using RosSocket second = await TestTransports.ConnectAsync("net", "microsoft", bridge.Uri, Output);
        string topic = UniqueName.For("/shared");
        string service = UniqueName.For("/shared_service");
        string action = UniqueName.For("/shared_action");
        RosSocket[] sockets = { first, second };

        (string Advertise, string Subscribe, string Goal)[] minted = sockets.Select(socket => (
            socket.Advertise<M.Std.String>(topic),
            socket.Subscribe<M.Std.String>(topic, _ => { }),
            socket.SendActionGoal<M2.ActionTutorialsInterfaces.FibonacciGoal, M2.ActionTutorialsInterfaces.FibonacciFeedback, M2.ActionTutorialsInterfaces.FibonacciResult>(
                action, "action_tutorials_interfaces/action/Fibonacci", new M2.ActionTutorialsInterfaces.FibonacciGoal { order = 1 }, null, _ => { }))).ToArray();
        await Task.WhenAll(sockets.Select(s => s.CallServiceAsync<M.Std.String, M.Std.String>(service, new M.Std.String()).WaitAsync(Bound)));
        string[] calls = bridge.ReceivedOps("call_service").Select(m => m.GetProperty("id").GetString()!).ToArray();

        // The real ROS 2 bridge keeps one goal table for every connection, so a counter alone
        // (send_action_goal:/a:1 from two processes) would collide; each socket adds its own token.
        Assert.NotEqual(minted[0].Advertise, minted[1].Advertise);
        Assert.NotEqual(minted[0].Subscribe, minted[1].Subscribe);
        Assert.NotEqual(minted[0].Goal, minted[1].Goal);
        Assert.Equal(2, calls.Distinct().Count());
        string[] tokens = minted.Select(m => TokenOf("advertise", topic, m.Advertise)).ToArray();
        Assert.NotEqual(tokens[0], tokens[1]);
        for (int s = 0; s < 2; s++)
        {
            // One token per socket, in ids that still read op:name:token:n.
            Assert.Equal(tokens[s], TokenOf("subscribe", topic, minted[s].Subscribe));
            Assert.Equal(tokens[s], TokenOf("send_action_goal", action, minted[s].Goal));
        }

        Assert.All(calls, id => Assert.Contains(TokenOf("call_service", service, id), tokens));
    }

    private static string TokenOf(string op, string name, string id)
    {
        Match match = Regex.Match(id, $"^{Regex.Escape(op)}:{Regex.Escape(name)}:(?<token>[0-9a-f]{{16}}):[0-9]+$");
        Assert.True(match.Success, $"'{id}' is not {op}:{name}:<16 hex digits>:<n>");
        return match.Groups["token"].Value;
    }
}
