namespace RosSharp.Tests.RealRos1;

using System;
using System.Collections.Concurrent;
using System.IO;
using System.Linq;
using System.Net.Http;
using System.Text;
using System.Threading.Tasks;
using System.Xml.Linq;
using RosSharp.RosBridgeClient;
using Operations = RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using StdString = RosSharp.RosBridgeClient.MessageTypes.Std.String;

/// <summary>Where the real ROS 1 bridge and its ROS master are, and connections to them.</summary>
public static class RealRos1
{
    /// <summary>The variable naming the real rosbridge's WebSocket address.</summary>
    public const string UriVariable = "ROSSHARP_REAL_ROS1";

    /// <summary>The variable naming the rig script that runs a real actionlib client (docs/ros1.md, Against a real ROS 1 bridge).</summary>
    public const string RigVariable = "ROSSHARP_REAL_ROS1_RIG";

    /// <summary>
    /// The variable holding the secret of a real bridge that runs with authentication (rosauth's MAC
    /// node beside it): then every socket of this lane authenticates, and the authentication tests run.
    /// </summary>
    public const string SecretVariable = "ROSSHARP_REAL_ROS1_AUTH_SECRET";

    /// <summary>The variable naming the ROS master's XML-RPC address; <c>http://127.0.0.1:11311</c> if unset.</summary>
    public const string MasterVariable = "ROS_MASTER_URI";

    /// <summary>How long one test of this lane may take: the real bridge and ROS's graph are slower than loopback.</summary>
    public const int TestTimeoutMilliseconds = 60_000;

    /// <summary>The real bridge's address, or null when this lane is off.</summary>
    public static Uri? Uri => Environment.GetEnvironmentVariable(UriVariable) is { Length: > 0 } text ? new Uri(text) : null;

    /// <summary>The real bridge's authentication secret, or null when it runs without authentication.</summary>
    public static string? Secret => Environment.GetEnvironmentVariable(SecretVariable) is { Length: > 0 } secret ? secret : null;

    /// <summary>A fresh <c>auth</c> for the real bridge with <paramref name="secret"/>, as the rig's clients and the bridge see each other on loopback.</summary>
    public static Operations.Authentication Authentication(string secret) =>
        RosAuthentication.Create(secret, "127.0.0.1", "127.0.0.1", "admin", TimeSpan.FromMinutes(5));

    /// <summary>The rig script, or null when it is not named or not there.</summary>
    public static string? RigScript => Environment.GetEnvironmentVariable(RigVariable) is { Length: > 0 } path && File.Exists(path) ? path : null;

    /// <summary>
    /// Why a test of this lane cannot run here, or null when it can. CI has no ROS, so the lane is a
    /// developer's check of what our embedded bridge cannot prove: that the real one agrees.
    /// </summary>
    public static string? SkipReason(bool needsRig, bool authenticated = false) =>
        Uri is null ? $"needs a real ROS 1 rosbridge: set {UriVariable}=ws://127.0.0.1:9090 (docs/ros1.md, Against a real ROS 1 bridge)"
        : Secret is not null && !authenticated ? $"needs a real ROS 1 rosbridge without authentication ({SecretVariable} is set: only the authentication tests run)"
        : needsRig && RigScript is null ? $"needs the real-ROS 1 rig's script (a real actionlib client; restarting the bridge): set {RigVariable}=/path/to/rig.sh"
        : null;

    /// <summary>A socket connected to the real bridge, logging to the test's output.</summary>
    public static async Task<RosSocket> ConnectAsync(ITestOutputHelper output, Func<RosSocketOptions, RosSocketOptions>? adjust = null)
    {
        RosSocketOptions options = TestTransports.Options("microsoft", output);
        if (Secret is { } secret)
        {
            options = options with { Authenticate = () => Authentication(secret) };
        }

        var socket = new RosSocket(new WebSocketNetProtocol(Uri ?? throw new InvalidOperationException($"{UriVariable} is not set.")), adjust?.Invoke(options) ?? options);
        await socket.ConnectAsync().WaitAsync(Poll.DefaultTimeout);
        return socket;
    }

    /// <summary>
    /// Publishes <paramref name="text"/> until it arrives in <paramref name="received"/>: until the
    /// real bridge has wired its ROS publisher to the subscriber, publishes are lost.
    /// </summary>
    public static async Task PublishUntilReceivedAsync(RosSocket publisher, string id, ConcurrentQueue<string> received, string text, TimeSpan within)
    {
        DateTime deadline = DateTime.UtcNow + within;
        while (!received.Contains(text))
        {
            Assert.True(DateTime.UtcNow < deadline, $"'{text[..Math.Min(text.Length, 20)]}…' never arrived within {within.TotalSeconds} s");
            await publisher.PublishAsync(id, new StdString { data = text });
            await Task.Delay(200);
        }
    }

    /// <summary>Whether the ROS master lists any publisher of <paramref name="topic"/> (its <c>getSystemState</c>).</summary>
    public static async Task<bool> HasPublisherAsync(string topic)
    {
        string master = Environment.GetEnvironmentVariable(MasterVariable) is { Length: > 0 } m ? m : "http://127.0.0.1:11311";
        const string Call = "<?xml version=\"1.0\"?><methodCall><methodName>getSystemState</methodName><params><param><value><string>/rossharp_tests</string></value></param></params></methodCall>";
        using var http = new HttpClient { Timeout = TimeSpan.FromSeconds(5) };
        using HttpResponseMessage reply = await http.PostAsync(master, new StringContent(Call, Encoding.UTF8, "text/xml"));
        XDocument document = XDocument.Parse(await reply.Content.ReadAsStringAsync());

        // [code, message, [publishers, subscribers, services]]; publishers is [[topic, [node, ...]], ...].
        XElement state = document.Descendants("params").Single().Element("param")!.Element("value")!.Element("array")!.Element("data")!;
        XElement publishers = state.Elements("value").ElementAt(2).Element("array")!.Element("data")!.Elements("value").First();
        return publishers.Element("array")!.Element("data")!.Elements("value")
            .Select(entry => entry.Element("array")!.Element("data")!.Elements("value").First().Value)
            .Contains(topic, StringComparer.Ordinal);
    }
}
