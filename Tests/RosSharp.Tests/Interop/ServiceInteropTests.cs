namespace RosSharp.Tests.Interop;

using System;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Bridge;
using Xunit;

// Services both ways between roslibjs's Service and our RosSocket, through the embedded bridge,
// with non-ASCII text in the request and the response, and refusals both ways.
[Collection(InteropCollection.Name)]
[TestKind(Kind.Interop)]
public class ServiceInteropTests
{
    private static readonly TimeSpan Limit = NodePeer.Limit;

    [Fact]
    public async Task Roslibjs_calls_our_service_with_non_ascii_text_and_gets_our_answer()
    {
        await using var run = await InteropSession.StartAsync("echo");
        string service = run.Name;
        RosSocket socket = await run.ConnectAsync();
        var requests = new Inbox<string>();
        socket.AdvertiseService<EchoRequest, EchoResponse>(service, (EchoRequest request, out EchoResponse response) =>
        {
            requests.Add(request.text);
            response = new EchoResponse { text = request.text, utf8_bytes = Encoding.UTF8.GetByteCount(request.text) };
            return true;
        });
        await socket.PingAsync();

        NodePeer caller = await run.StartPeerAsync("service-caller.mjs", "--service", service, "--type", EchoRequest.RosMessageName, "--text", Payloads.Text);
        JsonElement response = await caller.EndsWithAsync("response");

        Assert.Equal(Payloads.Text, await requests.NextAsync(Limit));
        Assert.Equal(Payloads.Text, response.At("values").Str("text"));
        Assert.Equal(Encoding.UTF8.GetByteCount(Payloads.Text), response.At("values", "utf8_bytes").GetInt32());
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Roslibjs_that_set_a_fragment_size_puts_our_long_answer_back_together_from_fragments()
    {
        await using var run = await InteropSession.StartAsync("echo");
        string service = run.Name;
        RosSocket socket = await run.ConnectAsync();
        socket.AdvertiseService<EchoRequest, EchoResponse>(service, (EchoRequest request, out EchoResponse response) =>
        {
            response = new EchoResponse { text = request.text, utf8_bytes = Encoding.UTF8.GetByteCount(request.text) };
            return true;
        });
        await socket.PingAsync();
        string text = string.Concat(System.Linq.Enumerable.Repeat(Payloads.Text, 100));

        // The reply carries roslibjs's call id, so its fragments do too; a publish would carry the
        // id 0, which roslibjs 2.1.0 skips (it drops fragments with a falsy id), with rosbridge_server as here.
        NodePeer caller = await run.StartPeerAsync("service-caller.mjs", "--service", service, "--type", EchoRequest.RosMessageName, "--text", text, "--fragment-size", "256");
        JsonElement response = await caller.EndsWithAsync("response");

        Assert.Equal(text, response.At("values").Str("text"));
        Assert.True(response.At("fragments").GetInt32() >= text.Length / 256, "roslibjs was handed too few fragments");
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task Roslibjs_hears_our_refusal_as_rosbridge_delivers_it_a_response_of_defaults()
    {
        // rosbridge ignores an advertiser's result:false and answers its caller with the values;
        // our refusal sends {} (a text there would be dropped and the caller would wait for ever).
        await using var run = await InteropSession.StartAsync("echo");
        string service = run.Name;
        RosSocket socket = await run.ConnectAsync();
        socket.AdvertiseService<EchoRequest, EchoResponse>(service, (EchoRequest _, out EchoResponse response) =>
        {
            response = new EchoResponse();
            return false;
        });
        await socket.PingAsync();

        NodePeer caller = await run.StartPeerAsync("service-caller.mjs", "--service", service, "--type", EchoRequest.RosMessageName, "--text", Payloads.Text);
        JsonElement response = await caller.EndsWithAsync("response");

        Assert.Equal("{}", response.At("values").GetRawText());
        run.AssertBridgeLoggedNoErrors();
    }

    [Fact]
    public async Task We_call_a_roslibjs_service_with_non_ascii_text_and_get_its_answer()
    {
        await using var run = await InteropSession.StartAsync("echo");
        string service = run.Name;
        NodePeer server = await run.StartReadyPeerAsync("service-server.mjs", "--service", service, "--type", EchoRequest.RosMessageName);
        RosSocket socket = await run.ConnectAsync();

        EchoResponse response = await socket.CallServiceAsync<EchoRequest, EchoResponse>(service, new EchoRequest { text = Payloads.Text }, Limit);

        Assert.Equal(Payloads.Text, response.text);
        // Node counted the bytes of the text it decoded: the same text, the same UTF-8.
        Assert.Equal(Encoding.UTF8.GetByteCount(Payloads.Text), response.utf8_bytes);
        Assert.Equal(Payloads.Text, (await server.EndsWithAsync("request")).At("args").Str("text"));
        run.AssertBridgeLoggedNoErrors();
    }

    // roslibjs's refusal (result:false, no values) and its advertiseAsync's throw (values: the
    // error's text) are both answers the real rosbridge drops: its caller waits for ever. The
    // embedded bridge fails the call instead, saying what was wrong (and the text, if any).
    [Theory]
    [InlineData("refuse", "the field 'values' is missing")]
    [InlineData("throw", "the field 'values' is a string (\"Error: the roslibjs service refuses this request\")")]
    public async Task A_roslibjs_service_that_refuses_fails_our_call_with_what_was_wrong(string mode, string reason)
    {
        await using var run = await InteropSession.StartAsync("echo");
        string service = run.Name;
        NodePeer server = await run.StartReadyPeerAsync("service-server.mjs", "--service", service, "--type", EchoRequest.RosMessageName, "--mode", mode);
        RosSocket socket = await run.ConnectAsync();

        RosServiceException refused = await Assert.ThrowsAsync<RosServiceException>(
            () => socket.CallServiceAsync<EchoRequest, EchoResponse>(service, new EchoRequest { text = Payloads.Text }, Limit));

        Assert.Contains(reason, refused.Message);
        await server.EndsWithAsync("request");
        run.AssertBridgeLoggedNoErrors();
    }
}
