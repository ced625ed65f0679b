namespace RosSharp.Tests.Bridge;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using Xunit;

[TestKind(Kind.Integration)]
public class ServiceRelayTests : IClassFixture<BridgeFixture>
{
    private readonly BridgeFixture bridge;

    public ServiceRelayTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Theory]
    [InlineData(SerializerEnum.Microsoft)]
    [InlineData(SerializerEnum.Newtonsoft_JSON)]
    public async Task A_call_reaches_the_provider_and_its_response_comes_back_to_the_caller(SerializerEnum serializer)
    {
        string service = Names.Unique("/add_two_ints");
        await using RosSocket provider = await BridgeClient.ConnectAsync(bridge.Uri, serializer);
        provider.AdvertiseService<AddTwoIntsRequest, AddTwoIntsResponse>(service, (AddTwoIntsRequest request, out AddTwoIntsResponse response) =>
        {
            response = new AddTwoIntsResponse { sum = request.a + request.b };
            return true;
        });
        await provider.CaughtUpAsync();
        await using RosSocket caller = await BridgeClient.ConnectAsync(bridge.Uri, serializer);

        AddTwoIntsResponse sum = await Wait.ForAsync(
            caller.CallServiceAsync<AddTwoIntsRequest, AddTwoIntsResponse>(service, new AddTwoIntsRequest { a = 40, b = 2 }),
            "the service's response");

        Assert.Equal(42, sum.sum);
    }

    [Fact]
    public async Task The_provider_is_called_under_the_bridges_id_and_the_caller_answered_under_its_own()
    {
        string service = Names.Unique("/raw_service");
        await using RawClient provider = await AdvertiseRawAsync(service, "example_interfaces/srv/AddTwoInts");
        await using RawClient first = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient second = await RawClient.ConnectAsync(bridge.Uri);

        // Both callers use the same id: the bridge must keep their calls apart.
        await first.SendAsync(new { op = "call_service", id = "call-1", service, args = new { a = 1, b = 1 } });
        JsonElement firstCall = await provider.ExpectAsync("call_service");
        await second.SendAsync(new { op = "call_service", id = "call-1", service, args = new { a = 2, b = 2 } });
        JsonElement secondCall = await provider.ExpectAsync("call_service");

        Assert.Matches($"^service_request:{service}:[0-9]+$", firstCall.Str("id"));
        Assert.NotEqual(firstCall.Str("id"), secondCall.Str("id"));
        Assert.Equal(1, firstCall.GetProperty("args").GetProperty("a").GetInt32());
        await provider.SendAsync(new { op = "service_response", id = secondCall.Str("id"), service, values = new { sum = 4 }, result = true });
        await provider.SendAsync(new { op = "service_response", id = firstCall.Str("id"), service, values = new { sum = 2 }, result = true });
        JsonElement firstAnswer = await first.ExpectAsync("service_response");
        JsonElement secondAnswer = await second.ExpectAsync("service_response");
        Assert.Equal("call-1", firstAnswer.Str("id"));
        Assert.Equal(2, firstAnswer.GetProperty("values").GetProperty("sum").GetInt32());
        Assert.True(firstAnswer.GetProperty("result").GetBoolean());
        Assert.Equal("call-1", secondAnswer.Str("id"));
        Assert.Equal(4, secondAnswer.GetProperty("values").GetProperty("sum").GetInt32());
    }

    [Theory]
    [InlineData("refuse")]
    [InlineData("throw")]
    public async Task A_refused_or_failed_call_reaches_the_caller_as_rosbridge_delivers_it_a_response_of_defaults(string mode)
    {
        // rosbridge (ros1 and ros2 service_response.py) ignores result:false and answers the ROS
        // caller with the provider's values; our provider sends {} (the only failure rosbridge
        // does not drop), so the caller gets a response with every field at its default.
        string service = Names.Unique("/refusing");
        await using RosSocket provider = await BridgeClient.ConnectAsync(bridge.Uri);
        provider.AdvertiseService<AddTwoIntsRequest, AddTwoIntsResponse>(service, (_, _) => mode == "throw"
            ? throw new InvalidOperationException("the handler broke")
            : Task.FromResult<AddTwoIntsResponse?>(null));
        await provider.CaughtUpAsync();
        await using RosSocket caller = await BridgeClient.ConnectAsync(bridge.Uri);

        AddTwoIntsResponse response = await Wait.ForAsync(
            caller.CallServiceAsync<AddTwoIntsRequest, AddTwoIntsResponse>(service, new AddTwoIntsRequest { a = 1, b = 2 }),
            "the response");

        Assert.Equal(0, response.sum);
    }

    [Fact]
    public async Task A_providers_result_false_reaches_the_caller_as_result_true_with_its_values()
    {
        (string service, _, JsonElement answer, List<JsonElement> toProvider) = await AnswerRawCallAsync("""{"values":{"sum":3},"result":false}""");

        Assert.Equal($"{{\"op\":\"service_response\",\"id\":\"c\",\"service\":\"{service}\",\"values\":{{\"sum\":3}},\"result\":true}}", answer.GetRawText());
        Assert.Empty(toProvider);
    }

    // The real bridges drop these (basic_type_check raises for a non-dict values; message["values"]
    // raises without one), and the ROS caller waits for ever: roslibjs's Service.advertise sends
    // the second on a refusal, its advertiseAsync the first on a throw. Ours tells the provider
    // which field was wrong and fails the call for the caller in rosbridge's error shape
    // (call_service.py _failure: result false, the reason as values).
    [Theory]
    [InlineData("""{"values":"it broke","result":false}""", "is a string (\"it broke\")")]
    [InlineData("""{"result":false}""", "is missing")]
    [InlineData("""{"values":[3],"result":true}""", "is an array")]
    public async Task A_response_rosbridge_would_drop_is_refused_naming_values_and_the_caller_gets_an_error(string answer, string problem)
    {
        (_, string callId, JsonElement failed, List<JsonElement> toProvider) = await AnswerRawCallAsync(answer);
        JsonElement status = Assert.Single(toProvider);

        Assert.Equal("c", failed.Str("id"));
        Assert.False(failed.GetProperty("result").GetBoolean());
        Assert.Contains($"the field 'values' {problem}", failed.Str("values"), StringComparison.Ordinal);
        Assert.Equal("error", status.Str("level"));
        Assert.Contains($"service_response: the field 'values' {problem}", status.Str("msg"), StringComparison.Ordinal);
        Assert.Contains(callId, status.Str("msg"), StringComparison.Ordinal);
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public async Task A_call_without_args_reaches_the_provider_with_an_empty_request_object(bool nullArgs)
    {
        // rosbridge hands a provider a whole request; roslibjs's Service.advertise passes it on as is.
        string service = Names.Unique("/no_args");
        await using RawClient provider = await AdvertiseRawAsync(service, "std_srvs/srv/Empty");
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);

        await caller.SendTextAsync(nullArgs
            ? $"{{\"op\":\"call_service\",\"id\":\"bare\",\"service\":\"{service}\",\"args\":null}}"
            : $"{{\"op\":\"call_service\",\"id\":\"bare\",\"service\":\"{service}\"}}");
        JsonElement call = await provider.ExpectAsync("call_service");

        Assert.Equal(JsonValueKind.Object, call.GetProperty("args").ValueKind);
        Assert.Empty(call.GetProperty("args").EnumerateObject());
    }

    [Fact]
    public async Task A_call_to_a_service_nobody_offers_is_answered_at_once_with_result_false()
    {
        string service = Names.Unique("/nobody");
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);
        var clock = Stopwatch.StartNew();

        await caller.SendAsync(new { op = "call_service", id = "lonely", service, args = new { } });
        JsonElement answer = await caller.ExpectAsync("service_response", TimeSpan.FromSeconds(1));

        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(1));
        Assert.Equal("lonely", answer.Str("id"));
        Assert.Equal(service, answer.Str("service"));
        Assert.False(answer.GetProperty("result").GetBoolean());
        Assert.Contains(service, answer.Str("values"));
    }

    [Fact]
    public async Task A_call_pending_at_a_provider_that_disconnects_fails_at_once_with_the_reason()
    {
        string service = Names.Unique("/vanishing");
        var called = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        RosSocket provider = await BridgeClient.ConnectAsync(bridge.Uri);
        provider.AdvertiseService<AddTwoIntsRequest, AddTwoIntsResponse>(service, async (_, ct) =>
        {
            called.TrySetResult();
            await Task.Delay(Timeout.Infinite, ct);
            return null;
        });
        await provider.CaughtUpAsync();
        await using RosSocket caller = await BridgeClient.ConnectAsync(bridge.Uri);
        Task<AddTwoIntsResponse> call = caller.CallServiceAsync<AddTwoIntsRequest, AddTwoIntsResponse>(service, new AddTwoIntsRequest());
        await Wait.ForAsync(called.Task, "the call to reach the provider");

        await provider.DisposeAsync();
        var clock = Stopwatch.StartNew();
        var failed = await Assert.ThrowsAsync<RosServiceException>(() => Wait.ForAsync(call, "the call to fail", TimeSpan.FromSeconds(1)));

        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(1));
        Assert.Contains("disconnected", failed.Message);
    }

    [Fact]
    public async Task A_call_pending_at_a_provider_that_unadvertises_fails_with_the_reason()
    {
        string service = Names.Unique("/withdrawn");
        await using RawClient provider = await AdvertiseRawAsync(service, "example_interfaces/srv/AddTwoInts");
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);
        await caller.SendAsync(new { op = "call_service", id = "c", service });
        await provider.ExpectAsync("call_service");

        await provider.SendAsync(new { op = "unadvertise_service", service });
        JsonElement answer = await caller.ExpectAsync("service_response");

        Assert.False(answer.GetProperty("result").GetBoolean());
        Assert.Contains("withdrawn", answer.Str("values"));
    }

    [Fact]
    public async Task A_second_client_cannot_take_over_a_service_another_offers()
    {
        string service = Names.Unique("/taken");
        await using RawClient owner = await AdvertiseRawAsync(service, "std_srvs/Trigger");
        await using RawClient rival = await RawClient.ConnectAsync(bridge.Uri);

        await rival.SendAsync(new { op = "advertise_service", service, type = "std_srvs/Trigger" });

        JsonElement status = Assert.Single(await rival.CaughtUpAsync());
        Assert.Equal("error", status.Str("level"));
        Assert.Contains(service, status.Str("msg"));
    }

    /// <summary>
    /// Relays a call from a raw caller to a raw provider, which answers with the service_response
    /// fields in <paramref name="answer"/> (a JSON object); returns what the caller received and
    /// everything the bridge sent the provider in reply.
    /// </summary>
    private async Task<(string Service, string CallId, JsonElement Answer, List<JsonElement> ToProvider)> AnswerRawCallAsync(string answer)
    {
        string service = Names.Unique("/answering");
        await using RawClient provider = await AdvertiseRawAsync(service, "example_interfaces/srv/AddTwoInts");
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);
        await caller.SendAsync(new { op = "call_service", id = "c", service, args = new { a = 1, b = 2 } });
        string callId = (await provider.ExpectAsync("call_service")).Str("id")!;

        await provider.SendTextAsync($"{{\"op\":\"service_response\",\"id\":\"{callId}\",\"service\":\"{service}\",{answer[1..]}");
        JsonElement received = await caller.ExpectAsync("service_response");
        return (service, callId, received, await provider.CaughtUpAsync());
    }

    private async Task<RawClient> AdvertiseRawAsync(string service, string type)
    {
        RawClient provider = await RawClient.ConnectAsync(bridge.Uri);
        await provider.SendAsync(new { op = "advertise_service", service, type });
        Assert.Empty(await provider.CaughtUpAsync());
        return provider;
    }
}
