namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Globalization;
using System.Text.Json;
using System.Threading.Tasks;

/// <summary>
/// One run of Benchmarks/roslibjs/pubsub.mjs: roslibjs 2.1.0's plain loop of <c>publish</c>
/// calls to a WebSocket address, in a node process kept connected until disposed, so nothing it
/// still buffers is cut off before the subscriber has counted it.
/// </summary>
public sealed class RoslibjsPublisher : IAsyncDisposable
{
    private readonly Process node;

    private RoslibjsPublisher(Process node)
    {
        this.node = node;
    }

    /// <summary>
    /// Publishes <paramref name="total"/> messages of <paramref name="bytes"/> (<paramref name="kind"/>
    /// <c>string</c> or <c>image</c>, types of <paramref name="dialect"/> <c>ros2</c> or <c>ros1</c>)
    /// to <paramref name="topic"/> at <paramref name="uri"/>; returns once every publish call has
    /// returned, with how many it says it sent.
    /// </summary>
    public static async Task<(RoslibjsPublisher Publisher, int Sent)> PublishAsync(Uri uri, string topic, string kind, int bytes, int total, string dialect = "ros2")
    {
        var publisher = new RoslibjsPublisher(PeerProcess.Start(
            "node", RoslibjsThroughput.Folder, new[] { "pubsub.mjs", uri.ToString(), topic, kind, Invariant(bytes), Invariant(total), dialect }));
        try
        {
            string? line = await publisher.node.StandardOutput.ReadLineAsync().WaitAsync(Workload.Timeout);
            if (line is null)
            {
                throw new InvalidOperationException("roslibjs run failed: " + await publisher.node.StandardError.ReadToEndAsync());
            }

            using JsonDocument said = JsonDocument.Parse(line);
            return (publisher, said.RootElement.GetProperty("sent").GetInt32());
        }
        catch
        {
            await publisher.DisposeAsync();
            throw;
        }
    }

    public async ValueTask DisposeAsync()
    {
        node.Kill(entireProcessTree: true);
        await node.WaitForExitAsync();
        node.Dispose();
    }

    private static string Invariant(int value) => value.ToString(CultureInfo.InvariantCulture);
}
