namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Linq;
using System.Net;
using System.Net.WebSockets;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.AspNetCore.Builder;
using Microsoft.AspNetCore.Hosting;
using Microsoft.AspNetCore.Hosting.Server;
using Microsoft.AspNetCore.Hosting.Server.Features;
using Microsoft.AspNetCore.Http;
using Microsoft.AspNetCore.Http.Features;
using Microsoft.Extensions.DependencyInjection;

/// <summary>
/// The relay limit: a WebSocket server on Kestrel that forwards every frame from its <c>/pub</c>
/// client to its <c>/sub</c> client as received, without parsing or copying whole messages.
/// Nothing that relays WebSocket messages on this machine can do less work.
/// </summary>
public sealed class FrameForwarder : IAsyncDisposable
{
    private readonly WebApplication app;
    private TaskCompletionSource<WebSocket> subscriber = NewSubscriber();

    private FrameForwarder(WebApplication app)
    {
        this.app = app;
    }

    public Uri Uri { get; private set; } = null!;

    public static async Task<FrameForwarder> StartAsync()
    {
        WebApplicationBuilder builder = WebApplication.CreateEmptyBuilder(new WebApplicationOptions());
        builder.WebHost.UseKestrelCore().ConfigureKestrel(k => k.Listen(IPAddress.Loopback, 0));
        WebApplication app = builder.Build();
        var forwarder = new FrameForwarder(app);
        app.UseWebSockets();
        app.Run(forwarder.AcceptAsync);
        await app.StartAsync().ConfigureAwait(false);
        string bound = app.Services.GetRequiredService<IServer>().Features.GetRequiredFeature<IServerAddressesFeature>().Addresses.First();
        forwarder.Uri = new UriBuilder("ws", "127.0.0.1", new Uri(bound).Port).Uri;
        return forwarder;
    }

    public async ValueTask DisposeAsync()
    {
        await app.StopAsync().ConfigureAwait(false);
        await app.DisposeAsync().ConfigureAwait(false);
    }

    private static TaskCompletionSource<WebSocket> NewSubscriber() => new(TaskCreationOptions.RunContinuationsAsynchronously);

    private async Task AcceptAsync(HttpContext context)
    {
        if (!context.WebSockets.IsWebSocketRequest)
        {
            context.Response.StatusCode = 400;
            return;
        }

        using WebSocket socket = await context.WebSockets.AcceptWebSocketAsync().ConfigureAwait(false);
        var buffer = new byte[64 * 1024];
        if (context.Request.Path == "/sub")
        {
            subscriber.TrySetResult(socket);
            // Read only to see the close.
            while ((await socket.ReceiveAsync(buffer, context.RequestAborted).ConfigureAwait(false)).MessageType != WebSocketMessageType.Close)
            {
            }

            subscriber = NewSubscriber();
            return;
        }

        WebSocket target = await subscriber.Task.WaitAsync(TimeSpan.FromSeconds(10)).ConfigureAwait(false);
        while (true)
        {
            ValueWebSocketReceiveResult frame = await socket.ReceiveAsync(buffer.AsMemory(), context.RequestAborted).ConfigureAwait(false);
            if (frame.MessageType == WebSocketMessageType.Close)
            {
                await socket.CloseOutputAsync(WebSocketCloseStatus.NormalClosure, null, CancellationToken.None).ConfigureAwait(false);
                return;
            }

            await target.SendAsync(buffer.AsMemory(0, frame.Count), frame.MessageType, frame.EndOfMessage, context.RequestAborted).ConfigureAwait(false);
        }
    }
}
