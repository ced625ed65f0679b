namespace RosSharp.Tests.Bridge;

using System;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.Bridge;
using Xunit;

/// <summary>
/// One in-process bridge on an OS-assigned loopback port, shared by the tests of a class; tests
/// keep apart by unique names. The class fails if the bridge logged an error along the way.
/// </summary>
public sealed class BridgeFixture : IAsyncLifetime
{
    private readonly RecordingLoggerProvider log = new();
    private readonly ILoggerFactory loggers;
    private RosBridgeServer? server;

    public BridgeFixture()
    {
        loggers = LoggerFactory.Create(logging => logging.AddProvider(log));
    }

    public RosBridgeServer Server => server ?? throw new InvalidOperationException("The bridge has not started.");

    public Uri Uri => Server.Uri;

    public async Task InitializeAsync() =>
        server = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, LoggerFactory = loggers });

    public async Task DisposeAsync()
    {
        if (server is not null)
        {
            await server.DisposeAsync();
        }

        loggers.Dispose();
        Assert.True(log.Errors.IsEmpty, "The bridge logged errors: " + string.Join(Environment.NewLine, log.Errors));
    }
}
