namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using System.Text.Json;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;
using StdString = RosSharp.RosBridgeClient.MessageTypes.Std.String;

/// <summary>
/// Every envelope in <c>Operations</c> against the wire format of docs/rosbridge-protocol.md, Operations: field
/// names, order, and which optional fields are left out when unset.
/// </summary>
[TestKind(Kind.Unit)]
public class OperationJsonTests
{
    /// <summary>
    /// Each case: a name, the envelope, and the JSON it must become. "full" cases set every
    /// optional field; "minimal" cases leave them unset, and the JSON must not mention them.
    /// </summary>
    private static readonly (string Name, object Envelope, string Json)[] Cases =
    {
        ("advertise full", new Advertisement { id = "advertise:/chatter:1", topic = "/chatter", type = "std_msgs/String", latch = true, queue_size = 5 },
            """{"op":"advertise","id":"advertise:/chatter:1","topic":"/chatter","type":"std_msgs/String","latch":true,"queue_size":5}"""),
        ("advertise minimal", new Advertisement { topic = "/chatter", type = "std_msgs/String" },
            """{"op":"advertise","topic":"/chatter","type":"std_msgs/String"}"""),
        ("unadvertise full", new Unadvertisement { id = "unadvertise:/chatter:2", topic = "/chatter" },
            """{"op":"unadvertise","id":"unadvertise:/chatter:2","topic":"/chatter"}"""),
        ("unadvertise minimal", new Unadvertisement { topic = "/chatter" },
            """{"op":"unadvertise","topic":"/chatter"}"""),
        ("publish full", new Publication { id = "publish:/chatter:3", topic = "/chatter", msg = new StdString { data = "héllo ✓" } },
            """{"op":"publish","id":"publish:/chatter:3","topic":"/chatter","msg":{"data":"héllo ✓"}}"""),
        ("publish minimal", new Publication { topic = "/chatter", msg = new StdString() },
            """{"op":"publish","topic":"/chatter","msg":{"data":""}}"""),
        ("subscribe full", new Subscription { id = "subscribe:/chatter:4", topic = "/chatter", type = "std_msgs/String", throttle_rate = 100, queue_length = 2, fragment_size = 1000, compression = "none" },
            """{"op":"subscribe","id":"subscribe:/chatter:4","topic":"/chatter","type":"std_msgs/String","throttle_rate":100,"queue_length":2,"fragment_size":1000,"compression":"none"}"""),
        ("subscribe minimal", new Subscription { topic = "/chatter" },
            """{"op":"subscribe","topic":"/chatter"}"""),
        ("unsubscribe full", new Unsubscription { id = "subscribe:/chatter:4", topic = "/chatter" },
            """{"op":"unsubscribe","id":"subscribe:/chatter:4","topic":"/chatter"}"""),
        ("unsubscribe minimal", new Unsubscription { topic = "/chatter" },
            """{"op":"unsubscribe","topic":"/chatter"}"""),
        ("call_service full", new ServiceCall { id = "call_service:/add:5", service = "/add", args = new StdString { data = "x" }, fragment_size = 1000, compression = "none", timeout = 2.5 },
            """{"op":"call_service","id":"call_service:/add:5","service":"/add","args":{"data":"x"},"fragment_size":1000,"compression":"none","timeout":2.5}"""),
        ("call_service whole-second timeout", new ServiceCall { id = "c", service = "/add", timeout = 5 },
            """{"op":"call_service","id":"c","service":"/add","timeout":5}"""),
        ("call_service minimal", new ServiceCall { service = "/add" },
            """{"op":"call_service","service":"/add"}"""),
        ("advertise_service", new ServiceAdvertisement { type = "std_srvs/Trigger", service = "/trigger" },
            """{"op":"advertise_service","type":"std_srvs/Trigger","service":"/trigger"}"""),
        ("unadvertise_service", new ServiceUnadvertisement { service = "/trigger" },
            """{"op":"unadvertise_service","service":"/trigger"}"""),
        ("service_response full", new ServiceResponse { id = "service_request:/trigger:1", service = "/trigger", values = new StdString { data = "ok" }, result = true },
            """{"op":"service_response","id":"service_request:/trigger:1","service":"/trigger","values":{"data":"ok"},"result":true}"""),
        ("service_response error text", new ServiceResponse { id = "service_request:/trigger:2", service = "/trigger", values = "it broke", result = false },
            """{"op":"service_response","id":"service_request:/trigger:2","service":"/trigger","values":"it broke","result":false}"""),
        ("service_response minimal", new ServiceResponse { service = "/trigger" },
            """{"op":"service_response","service":"/trigger","result":false}"""),
        ("advertise_action", new ActionAdvertisement { type = "action_tutorials_interfaces/action/Fibonacci", action = "/fibonacci" },
            """{"op":"advertise_action","type":"action_tutorials_interfaces/action/Fibonacci","action":"/fibonacci"}"""),
        ("unadvertise_action", new ActionUnadvertisement { action = "/fibonacci" },
            """{"op":"unadvertise_action","action":"/fibonacci"}"""),
        ("send_action_goal full", new ActionGoalRequest { id = "send_action_goal:/fibonacci:6", action = "/fibonacci", action_type = "action_tutorials_interfaces/action/Fibonacci", args = new StdString { data = "g" }, feedback = true, fragment_size = 1000, compression = "none" },
            """{"op":"send_action_goal","id":"send_action_goal:/fibonacci:6","action":"/fibonacci","action_type":"action_tutorials_interfaces/action/Fibonacci","args":{"data":"g"},"feedback":true,"fragment_size":1000,"compression":"none"}"""),
        ("send_action_goal minimal", new ActionGoalRequest { id = "g", action = "/fibonacci", action_type = "action_tutorials_interfaces/action/Fibonacci" },
            """{"op":"send_action_goal","id":"g","action":"/fibonacci","action_type":"action_tutorials_interfaces/action/Fibonacci","feedback":false}"""),
        ("cancel_action_goal", new ActionCancelRequest { id = "send_action_goal:/fibonacci:6", action = "/fibonacci" },
            """{"op":"cancel_action_goal","id":"send_action_goal:/fibonacci:6","action":"/fibonacci"}"""),
        ("action_feedback", new ActionFeedbackMessage { id = "action_goal:/fibonacci:1", action = "/fibonacci", values = new StdString { data = "f" } },
            """{"op":"action_feedback","id":"action_goal:/fibonacci:1","action":"/fibonacci","values":{"data":"f"}}"""),
        ("action_result", new ActionResultMessage { id = "action_goal:/fibonacci:1", action = "/fibonacci", values = new StdString { data = "r" }, status = 4, result = true },
            """{"op":"action_result","id":"action_goal:/fibonacci:1","action":"/fibonacci","values":{"data":"r"},"status":4,"result":true}"""),
        ("action_result rejected", new ActionResultMessage { id = "action_goal:/fibonacci:2", action = "/fibonacci", values = "no such action", status = 0, result = false },
            """{"op":"action_result","id":"action_goal:/fibonacci:2","action":"/fibonacci","values":"no such action","status":0,"result":false}"""),
        ("fragment", new FragmentMessage { id = "big", data = "{\"op\":", num = 0, total = 3 },
            """{"op":"fragment","id":"big","data":"{\"op\":","num":0,"total":3}"""),
        ("status full", new StatusMessage { id = "publish:/chatter:3", level = "error", msg = "no such topic" },
            """{"op":"status","id":"publish:/chatter:3","level":"error","msg":"no such topic"}"""),
        ("status minimal", new StatusMessage { level = "info", msg = "hi" },
            """{"op":"status","level":"info","msg":"hi"}"""),
        ("set_level full", new SetLevel { id = "set_level:warning:7", level = "warning" },
            """{"op":"set_level","id":"set_level:warning:7","level":"warning"}"""),
        ("set_level minimal", new SetLevel { level = "none" },
            """{"op":"set_level","level":"none"}"""),
        ("auth", new Authentication { mac = "m", client = "192.168.1.2", dest = "192.168.1.3", rand = "r", t = new AuthTime { secs = 1700000000, nsecs = 5 }, level = "admin", end = new AuthTime { secs = 1700000600, nsecs = 0 } },
            """{"op":"auth","mac":"m","client":"192.168.1.2","dest":"192.168.1.3","rand":"r","t":1700000000,"level":"admin","end":1700000600}"""),
        ("auth time", new AuthTime { secs = -1, nsecs = 0 },
            """-1"""),
    };

    /// <summary>docs/rosbridge-protocol.md, Operations: each op's required and optional fields, besides <c>op</c>.</summary>
    private static readonly Dictionary<string, (string[] Required, string[] Optional)> WireFields = new(StringComparer.Ordinal)
    {
        ["advertise"] = (new[] { "topic", "type" }, new[] { "id", "latch", "queue_size" }),
        ["unadvertise"] = (new[] { "topic" }, new[] { "id" }),
        ["publish"] = (new[] { "topic", "msg" }, new[] { "id" }),
        ["subscribe"] = (new[] { "topic" }, new[] { "id", "type", "throttle_rate", "queue_length", "fragment_size", "compression" }),
        ["unsubscribe"] = (new[] { "topic" }, new[] { "id" }),
        ["call_service"] = (new[] { "service" }, new[] { "id", "args", "fragment_size", "compression", "timeout" }),
        ["advertise_service"] = (new[] { "type", "service" }, Array.Empty<string>()),
        ["unadvertise_service"] = (new[] { "service" }, Array.Empty<string>()),
        ["service_response"] = (new[] { "service", "result" }, new[] { "id", "values" }),
        ["advertise_action"] = (new[] { "type", "action" }, Array.Empty<string>()),
        ["unadvertise_action"] = (new[] { "action" }, Array.Empty<string>()),
        ["send_action_goal"] = (new[] { "action", "action_type" }, new[] { "id", "args", "feedback", "fragment_size", "compression" }),
        ["cancel_action_goal"] = (new[] { "id", "action" }, Array.Empty<string>()),
        ["action_feedback"] = (new[] { "id", "action", "values" }, Array.Empty<string>()),
        ["action_result"] = (new[] { "id", "action", "values", "status", "result" }, Array.Empty<string>()),
        ["fragment"] = (new[] { "id", "data", "num", "total" }, Array.Empty<string>()),
        ["status"] = (new[] { "level", "msg" }, new[] { "id" }),
        ["set_level"] = (new[] { "level" }, new[] { "id" }),
        ["auth"] = (new[] { "mac", "client", "dest", "rand", "t", "level", "end" }, Array.Empty<string>()),
    };

    public static TheoryData<string, string> CaseNames()
    {
        var data = new TheoryData<string, string>();
        foreach (string serializer in SerializerCases.Names)
        {
            foreach ((string name, _, _) in Cases)
            {
                data.Add(serializer, name);
            }
        }

        return data;
    }

    [Theory]
    [MemberData(nameof(CaseNames))]
    public void Each_envelope_is_written_exactly_as_the_golden_json(string serializer, string name)
    {
        (_, object envelope, string json) = Cases.Single(c => c.Name == name);

        string written = Encoding.UTF8.GetString(SerializerCases.ByName(serializer).Serialize(envelope));

        Assert.Equal(json, written);
    }

    [Theory]
    [MemberData(nameof(CaseNames))]
    public void Each_envelope_is_read_back_into_the_same_json(string serializer, string name)
    {
        (_, object envelope, string json) = Cases.Single(c => c.Name == name);
        ISerializer format = SerializerCases.ByName(serializer);

        object read = typeof(ISerializer).GetMethod(nameof(ISerializer.Deserialize))!
            .MakeGenericMethod(envelope.GetType())
            .Invoke(format, new object[] { (ReadOnlyMemory<byte>)Encoding.UTF8.GetBytes(json) })!;

        Assert.Equal(json, Encoding.UTF8.GetString(format.Serialize(read)));
    }

    [Fact]
    public void Every_golden_json_has_exactly_the_fields_that_rosbridge_defines_for_its_op()
    {
        foreach ((string name, _, string json) in Cases.Where(c => c.Envelope is not AuthTime))
        {
            using var document = JsonDocument.Parse(json);
            string op = document.RootElement.GetProperty("op").GetString()!;
            string[] fields = document.RootElement.EnumerateObject().Select(p => p.Name).Where(n => n != "op").ToArray();
            (string[] required, string[] optional) = WireFields[op];

            Assert.True(required.All(fields.Contains), $"{name}: missing one of {string.Join(", ", required)} in {json}");
            Assert.True(fields.All(f => required.Contains(f) || optional.Contains(f)), $"{name}: a field that {op} does not define in {json}");
            if (name.EndsWith("minimal", StringComparison.Ordinal))
            {
                // Unset optional fields are left out, not sent as null; bools and numbers that
                // the envelope declares non-nullable are the only optional fields allowed here.
                Assert.DoesNotContain("null", json, StringComparison.Ordinal);
            }
        }
    }

    [Fact]
    public void Every_envelope_type_has_a_golden_case_and_every_op_is_covered()
    {
        Type[] envelopes = typeof(Publication).Assembly.GetTypes()
            .Where(t => t.IsPublic && t.Namespace == typeof(Publication).Namespace)
            .ToArray();

        string[] untested = envelopes.Where(t => Cases.All(c => c.Envelope.GetType() != t)).Select(t => t.Name).ToArray();
        string[] unwritten = WireFields.Keys.Where(op => Cases.All(c => !c.Json.StartsWith($"{{\"op\":\"{op}\"", StringComparison.Ordinal))).ToArray();

        Assert.True(untested.Length == 0, "Envelopes without a golden case: " + string.Join(", ", untested));
        Assert.True(unwritten.Length == 0, "Ops without a golden case: " + string.Join(", ", unwritten));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public void A_message_passed_as_its_base_class_keeps_its_fields(string serializer)
    {
        Message message = new StdString { data = "kept" };

        string written = Encoding.UTF8.GetString(SerializerCases.ByName(serializer).Serialize(message));

        Assert.Equal("""{"data":"kept"}""", written);
    }
}
