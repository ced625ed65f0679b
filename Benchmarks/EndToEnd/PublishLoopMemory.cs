namespace RosSharp.Benchmarks.EndToEnd;

extern alias ros2;

using System;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;

/// <summary>
/// The publisher's peak working set for a plain <see cref="RosSocket.Publish"/> loop of 1 MiB
/// images, as a user writes it, with no window: measured in a child process of its own
/// (<c>Benchmarks publish-loop</c>), so neither the bridge nor earlier rows count in it.
/// </summary>
public static class PublishLoopMemory
{
    /// <summary>The child's mode name.</summary>
    public const string Mode = "publish-loop";

    /// <summary>The result: the child's peak, what its socket dropped, and what reached a subscriber through our bridge.</summary>
    public sealed record Result(int Count, long PeakWorkingSet, long Dropped, int Arrived, TimeSpan Wall);

    /// <summary>Starts our bridge and a subscriber here, runs the publishing child against it, and counts what arrives.</summary>
    public static async Task<Result> RunAsync(int count)
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0 });
        await using RosSocket subscriber = await RosSocketThroughput.ConnectAsync(new Uri(bridge.Uri, "/sub"), MicrosoftSerializer.Instance);
        string topic = "/publish_loop";
        int arrived = 0;
        subscriber.Subscribe<Ros2Image>(topic, _ => Interlocked.Increment(ref arrived));
        await subscriber.PingAsync();

        var clock = Stopwatch.StartNew();
        using var child = new Process
        {
            StartInfo = new ProcessStartInfo(Environment.ProcessPath!, $"{Self()}{Mode} {new Uri(bridge.Uri, "/pub")} {topic} {count}")
            {
                RedirectStandardOutput = true,
                UseShellExecute = false,
            },
        };
        child.Start();
        using var limit = new CancellationTokenSource(Workload.Timeout);
        string output = await child.StandardOutput.ReadToEndAsync(limit.Token);
        await child.WaitForExitAsync(limit.Token);
        TimeSpan wall = clock.Elapsed;
        long[] numbers = output.Trim().Split(' ').Select(n => long.Parse(n, CultureInfo.InvariantCulture)).ToArray();
        long dropped = numbers[1];

        // What the child sent is through the bridge once the subscriber has it all, or stops getting more.
        int seen = -1;
        while (Volatile.Read(ref arrived) != seen && Volatile.Read(ref arrived) < count - dropped)
        {
            seen = Volatile.Read(ref arrived);
            await Task.Delay(500, limit.Token);
        }

        return new Result(count, numbers[0], dropped, Volatile.Read(ref arrived), wall);
    }

    /// <summary>Under <c>dotnet</c> (as <c>dotnet run</c> may start it), the child needs this program's path as its first argument.</summary>
    /// <summary>What runs this program again in a child: the assembly's path when the host is <c>dotnet</c>.</summary>
    internal static string Self() =>
        Path.GetFileNameWithoutExtension(Environment.ProcessPath) == "dotnet" ? $"\"{typeof(PublishLoopMemory).Assembly.Location}\" " : "";

    /// <summary>The child: publishes <c>count</c> 1 MiB images in a plain loop, closes (sending what is queued), and prints its peak working set and the socket's dropped count.</summary>
    public static async Task<int> ChildAsync(string[] args)
    {
        var uri = new Uri(args[1]);
        string topic = args[2];
        int count = int.Parse(args[3], CultureInfo.InvariantCulture);
        Ros2Image image = Micro.SamplePayloads.Image(Workload.LargeBytes);
        using var peak = new PeakWorkingSet();
        RosSocket socket = await RosSocketThroughput.ConnectAsync(uri, MicrosoftSerializer.Instance);
        string id = socket.Advertise<Ros2Image>(topic);
        for (int i = 0; i < count; i++)
        {
            socket.Publish(id, image);
        }

        // Close sends what is still queued first, waiting up to the given time for it.
        socket.Close(60_000);
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{peak.Stop()} {socket.DroppedPublishes}"));
        return 0;
    }
}
