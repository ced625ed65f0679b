namespace RosSharp.Samples.Fibonacci.CommandLine;

using System;
using System.CommandLine;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>The options every Fibonacci program shares: which ROS, where the bridge is, which action, how to talk to it.</summary>
public sealed class ConnectionOptions
{
    /// <summary><c>--ros 1|2</c>.</summary>
    public Option<int> Ros { get; } = new("--ros")
    {
        Description = "ROS generation: 1 (actionlib over topics) or 2 (rosbridge action operations)",
        DefaultValueFactory = _ => 2,
    };

    /// <summary><c>--uri</c>.</summary>
    public Option<Uri> Uri { get; } = new("--uri")
    {
        Description = "rosbridge WebSocket address",
        DefaultValueFactory = _ => new Uri("ws://localhost:9090"),
        CustomParser = result =>
        {
            string text = result.Tokens[0].Value;
            if (System.Uri.TryCreate(text, UriKind.Absolute, out Uri? uri) && uri.Scheme is "ws" or "wss")
            {
                return uri;
            }

            result.AddError($"'{text}' is not a ws:// or wss:// address.");
            return null;
        },
    };

    /// <summary><c>--action</c>.</summary>
    public Option<string> Action { get; } = new("--action")
    {
        Description = "action name",
        DefaultValueFactory = _ => "/fibonacci",
    };

    /// <summary><c>--serializer microsoft|newtonsoft</c>.</summary>
    public Option<string> Serializer { get; } = new("--serializer")
    {
        Description = "JSON serializer: microsoft (System.Text.Json) or newtonsoft (Newtonsoft.Json)",
        DefaultValueFactory = _ => "microsoft",
    };

    /// <summary><c>--protocol websocket-net|websocket-sharp</c>.</summary>
    public Option<string> Protocol { get; } = new("--protocol")
    {
        Description = "WebSocket transport: websocket-net (ClientWebSocket) or websocket-sharp",
        DefaultValueFactory = _ => "websocket-net",
    };

    /// <summary><c>--verbose</c>.</summary>
    public Option<bool> Verbose { get; } = new("--verbose")
    {
        Description = "log the connection's own lines (Debug and up) to standard error; quiet by default",
    };

    /// <summary>Adds these options to <paramref name="command"/>, with their accepted values.</summary>
    public void AddTo(Command command)
    {
        Ros.AcceptOnlyFromAmong("1", "2");
        Serializer.AcceptOnlyFromAmong("microsoft", "newtonsoft");
        Protocol.AcceptOnlyFromAmong("websocket-net", "websocket-sharp");
        command.Options.Add(Ros);
        command.Options.Add(Uri);
        command.Options.Add(Action);
        command.Options.Add(Serializer);
        command.Options.Add(Protocol);
        command.Options.Add(Verbose);
    }

    /// <summary>A socket as the parsed options describe, not yet connected, logging through <paramref name="logging"/>.</summary>
    /// <param name="parsed">The parsed command line.</param>
    /// <param name="logging">From <see cref="ConsoleLogging.Create"/> with the <c>--verbose</c> value; the caller disposes it after the socket.</param>
    /// <param name="reconnect">Whether the socket reopens a broken connection (<see cref="ReconnectOptions.On"/>); off unless given.</param>
    public RosSocket CreateSocket(ParseResult parsed, ILoggerFactory logging, ReconnectOptions? reconnect = null)
    {
        ArgumentNullException.ThrowIfNull(parsed);
        ArgumentNullException.ThrowIfNull(logging);
        Uri uri = parsed.GetValue(Uri)!;
        IProtocol protocol = parsed.GetValue(Protocol) == "websocket-sharp" ? new WebSocketSharpProtocol(uri) : new WebSocketNetProtocol(uri);
        ISerializer serializer = parsed.GetValue(Serializer) == "newtonsoft" ? NewtonsoftSerializer.Instance : MicrosoftSerializer.Instance;
        return new RosSocket(protocol, RosSocketOptions.Default with
        {
            Serializer = serializer,
            AutoConnect = false,
            Logger = parsed.GetValue(Verbose) ? logging.CreateLogger(ConsoleLogging.SocketCategory) : null,
            Reconnect = reconnect ?? ReconnectOptions.Default,
        });
    }
}
