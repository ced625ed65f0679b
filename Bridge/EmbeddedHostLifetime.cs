namespace RosSharp.Bridge;

using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Hosting;

/// <summary>
/// A host lifetime that does nothing: the bridge is started and stopped by its owner
/// (<see cref="RosBridgeServer.StartAsync"/>, <see cref="RosBridgeServer.DisposeAsync"/>), never
/// by Ctrl+C hooks the default console lifetime would install in the embedding process.
/// </summary>
internal sealed class EmbeddedHostLifetime : IHostLifetime
{
    public Task WaitForStartAsync(CancellationToken cancellationToken) => Task.CompletedTask;

    public Task StopAsync(CancellationToken cancellationToken) => Task.CompletedTask;
}
