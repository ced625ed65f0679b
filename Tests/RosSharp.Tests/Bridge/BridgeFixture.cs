namespace RosSharp.Tests.Bridge;

using System;
using System.Threading.Tasks;
using RosSharp.Bridge;
using Xunit;

/// <summary>One in-process bridge on an OS-assigned loopback port, shared by the tests of a class; tests keep apart by unique names.</summary>
public sealed class BridgeFixture : IAsyncLifetime
{
    private RosBridgeServer? server;

    public RosBridgeServer Server => server ?? throw new InvalidOperationException("The bridge has not started.");

    public Uri Uri => Server.Uri;

    public async Task InitializeAsync() => server = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });

    public async Task DisposeAsync()
    {
        if (server is not null)
        {
            await server.DisposeAsync();
        }
    }
}
