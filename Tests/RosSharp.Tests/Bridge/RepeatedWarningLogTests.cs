namespace RosSharp.Tests.Bridge;

using System;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using Microsoft.Extensions.Logging;
using RosSharp.Bridge;
using Xunit;

// A client repeating bad input without bound costs the bridge's log one line per kind and
// interval, and the count of those held back is logged, exactly, when the client goes.
[TestKind(Kind.Integration)]
public class RepeatedWarningLogTests
{
    private const int Frames = 10_000;
    private const int Batch = 500;

    [Fact]
    public async Task Ten_thousand_malformed_frames_from_a_client_log_one_line_and_a_summary_with_the_exact_count()
    {
        var log = new RecordingLoggerProvider();
        using ILoggerFactory loggers = LoggerFactory.Create(logging => logging.AddProvider(log));
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, LoggerFactory = loggers });
        await using (RawClient client = await RawClient.ConnectAsync(bridge.Uri))
        {
            for (int sent = 0; sent < Frames; sent += Batch)
            {
                for (int n = 0; n < Batch; n++)
                {
                    await client.SendTextAsync("{\"op\":");
                }

                // Reads the statuses as it goes: the client still hears of every refusal.
                Assert.Equal(Batch, (await client.CaughtUpAsync()).Count(m => m.GetProperty("op").GetString() == "status"));
            }

            await client.SendAsync(new { op = "teleport" });
            await client.SendAsync(new { op = "teleport" });
            await client.CaughtUpAsync();

            Assert.Single(log.Warnings, IsUnreadable);
            Assert.Single(log.Warnings, line => line.Contains("teleport", StringComparison.Ordinal));
            Assert.DoesNotContain(log.Warnings, line => line.Contains("more like it", StringComparison.Ordinal));
        }

        await Wait.UntilAsync(() => log.Warnings.Count(line => line.Contains("more like it", StringComparison.Ordinal)) == 2, "the summaries when the client goes");
        Assert.Single(log.Warnings, line => line.EndsWith($"Refused an unreadable message: … and {Frames - 1} more like it in the last 10 s.", StringComparison.Ordinal));
        Assert.Single(log.Warnings, line => line.EndsWith("Refused an unknown op: … and 1 more like it in the last 10 s.", StringComparison.Ordinal));
        Assert.Single(log.Warnings, IsUnreadable);
    }

    private static bool IsUnreadable(string line) => line.Contains("Client 1: ", StringComparison.Ordinal) && !line.Contains("more like it", StringComparison.Ordinal) && !line.Contains("teleport", StringComparison.Ordinal);
}
