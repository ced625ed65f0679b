namespace RosSharp.Tests.RealRos1;

using System;
using System.IO;
using System.Linq;
using System.Net.Http;
using System.Text;
using System.Threading.Tasks;
using System.Xml.Linq;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Support;
using Xunit.Abstractions;

/// <summary>Where the real ROS 1 bridge and its ROS master are, and connections to them.</summary>
public static class RealRos1
{
    /// <summary>The variable naming the real rosbridge's WebSocket address.</summary>
    public const string UriVariable = "ROSSHARP_REAL_ROS1";

    /// <summary>The variable naming the rig script that runs a real actionlib client (docs/ros1.md, Against a real ROS 1 bridge).</summary>
    public const string RigVariable = "ROSSHARP_REAL_ROS1_RIG";

    /// <summary>The variable naming the ROS master's XML-RPC address; <c>http://127.0.0.1:11311</c> if unset.</summary>
    public const string MasterVariable = "ROS_MASTER_URI";

    /// <summary>How long one test of this lane may take: the real bridge and ROS's graph are slower than loopback.</summary>
    public const int TestTimeoutMilliseconds = 60_000;

    /// <summary>The real bridge's address, or null when this lane is off.</summary>
    public static Uri? Uri => Environment.GetEnvironmentVariable(UriVariable) is { Length: > 0 } text ? new Uri(text) : null;

    /// <summary>The rig script, or null when it is not named or not there.</summary>
    public static string? RigScript => Environment.GetEnvironmentVariable(RigVariable) is { Length: > 0 } path && File.Exists(path) ? path : null;

    /// <summary>
    /// Why a test of this lane cannot run here, or null when it can. CI has no ROS, so the lane is a
    /// developer's check of what our embedded bridge cannot prove: that the real one agrees.
    /// </summary>
    public static string? SkipReason(bool needsRig) =>
        Uri is null ? $"needs a real ROS 1 rosbridge: set {UriVariable}=ws://127.0.0.1:9090 (docs/ros1.md, Against a real ROS 1 bridge)"
        : needsRig && RigScript is null ? $"needs the real-ROS 1 rig's script for a real actionlib client: set {RigVariable}=/path/to/rig.sh"
        : null;

    /// <summary>A socket connected to the real bridge, logging to the test's output.</summary>
    public static async Task<RosSocket> ConnectAsync(ITestOutputHelper output, Func<RosSocketOptions, RosSocketOptions>? adjust = null)
    {
        RosSocketOptions options = TestTransports.Options("microsoft", output);
        var socket = new RosSocket(new WebSocketNetProtocol(Uri ?? throw new InvalidOperationException($"{UriVariable} is not set.")), adjust?.Invoke(options) ?? options);
        await socket.ConnectAsync().WaitAsync(Poll.DefaultTimeout);
        return socket;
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
