namespace RosSharp.Tests.Bridge;

using System.Text;
using System.Text.Json;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>
/// The bridge writes each relayed <c>action_feedback</c> straight from the advertiser's parsed
/// frame (<see cref="ActionFeedbackFrame"/>): its bytes must be those the serializer writes for
/// the same envelope, escaped ids and names included, conformed or relayed as received; and the
/// serializer's stack path for short plain strings must write what its literal path writes.
/// </summary>
[TestKind(Kind.Unit)]
public class RelayedFrameTests
{
    public static TheoryData<string> Names() => new()
    {
        "action_goal:/fibonacci:42",
        "",
        "quote \" backslash \\ newline \n tab \t nul \u0000",
        "non-ASCII ü ß 漢字",
        "outside the BMP \U0001F600",
        "a lone surrogate \ud800 here",
        new string('x', 128),
        new string('y', 129),
        new string('ü', 128),
    };

    [Theory]
    [MemberData(nameof(Names))]
    public void Feedback_relayed_as_received_is_the_serializers_envelope_byte_for_byte(string name)
    {
        const string values = "{\"partial_sequence\": [0, 1, 1],\"extra\":{\"s\":\"\\u00fc\"}}";
        using JsonDocument parsed = JsonDocument.Parse(values);

        byte[] frame = ActionFeedbackFrame.Write(name, "/act " + name, parsed.RootElement, RelayedFrame.AsReceived);

        byte[] expected = MicrosoftSerializer.Instance.Serialize(new ActionFeedbackMessage { id = name, action = "/act " + name, values = new RawJson(values) });
        Assert.Equal(Encoding.UTF8.GetString(expected), Encoding.UTF8.GetString(frame));
        Assert.Equal(expected, frame);
    }

    [Fact]
    public void Conformed_feedback_is_the_serializers_envelope_of_the_conformed_values()
    {
        var registry = new TypeRegistry(TypeRegistry.ReadEmbedded);
        MessageConformer feedback = registry.Action("action_tutorials_interfaces/action/Fibonacci")!.Feedback;
        // Spaces, and the field given as the bridge would not write it: the frame has the conformed form.
        const string values = "{ \"partial_sequence\" : [ 0, 1, 1, 2 ] }";
        using JsonDocument parsed = JsonDocument.Parse(values);

        byte[] frame = feedback.ConformFrame(parsed.RootElement, (v, write) => ActionFeedbackFrame.Write("g \"1\"", "/fibonacci", v, write));

        byte[] expected = MicrosoftSerializer.Instance.Serialize(new ActionFeedbackMessage { id = "g \"1\"", action = "/fibonacci", values = feedback.Conform(new RawJson(values)) });
        Assert.Equal(Encoding.UTF8.GetString(expected), Encoding.UTF8.GetString(frame));
        Assert.Contains("\"values\":{\"partial_sequence\":[0,1,1,2]}", Encoding.UTF8.GetString(frame));
    }

    [Fact]
    public void Feedback_that_does_not_fit_its_type_is_refused_with_the_field_named()
    {
        var registry = new TypeRegistry(TypeRegistry.ReadEmbedded);
        MessageConformer feedback = registry.Action("action_tutorials_interfaces/action/Fibonacci")!.Feedback;
        using JsonDocument parsed = JsonDocument.Parse("{\"partial_sequence\":[0,1.5]}");

        ConformanceException e = Assert.Throws<ConformanceException>(() => feedback.ConformFrame(parsed.RootElement, (v, write) => ActionFeedbackFrame.Write("g", "/fibonacci", v, write)));
        Assert.Contains("partial_sequence", e.Message);
    }

    [Theory]
    [MemberData(nameof(Names))]
    public void A_string_field_is_written_as_its_literal(string name)
    {
        byte[] written = MicrosoftSerializer.Instance.Serialize(new ActionFeedbackMessage { id = name, action = "a", values = new RawJson("1") });

        Assert.Equal("{\"op\":\"action_feedback\",\"id\":" + JsonStringLiteral.Quote(name) + ",\"action\":\"a\",\"values\":1}", Encoding.UTF8.GetString(written));
    }
}
