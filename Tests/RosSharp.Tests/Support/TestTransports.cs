namespace RosSharp.Tests.Support;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using Xunit;
using Xunit.Abstractions;

/// <summary>Both transports by name, and sockets on them, so every integration test runs on each.</summary>
public static class TestTransports
{
    /// <summary>Every transport's name, as theory data.</summary>
    public static TheoryData<string> Names => new() { "net", "sharp" };

    /// <summary>Every transport with every serializer, as theory data.</summary>
    public static TheoryData<string, string> WithSerializers
    {
        get
        {
            var data = new TheoryData<string, string>();
            foreach (string transport in Names)
            {
                foreach (string serializer in SerializerCases.Names)
                {
                    data.Add(transport, serializer);
                }
            }

            return data;
        }
    }

    /// <summary>The transport called <paramref name="name"/> to <paramref name="uri"/>; <c>user</c> is one of the test's own around ClientWebSocket.</summary>
    public static IProtocol Create(string name, Uri uri) => name switch
    {
        "net" => new WebSocketNetProtocol(uri),
        "sharp" => new WebSocketSharpProtocol(uri),
        // A user-written transport (not in Names): RosSocket cannot hand it its limits.
        "user" => new CountingProtocol(new WebSocketNetProtocol(uri), "\u0000"),
        _ => throw new ArgumentException($"No transport is called '{name}'.", nameof(name)),
    };

    /// <summary>Options for a test socket: no auto-connect, the serializer named, log lines to the test's output.</summary>
    public static RosSocketOptions Options(string serializer, ITestOutputHelper? output) => RosSocketOptions.Default with
    {
        Serializer = SerializerCases.ByName(serializer),
        AutoConnect = false,
        Log = output is null ? null : line => output.WriteLine(line),
    };

    /// <summary>A socket on transport <paramref name="transport"/>, connected to <paramref name="uri"/>.</summary>
    public static async Task<RosSocket> ConnectAsync(string transport, string serializer, Uri uri, ITestOutputHelper? output, Func<RosSocketOptions, RosSocketOptions>? adjust = null)
    {
        RosSocketOptions options = Options(serializer, output);
        var socket = new RosSocket(Create(transport, uri), adjust?.Invoke(options) ?? options);
        await socket.ConnectAsync().WaitAsync(Poll.DefaultTimeout).ConfigureAwait(false);
        return socket;
    }
}
