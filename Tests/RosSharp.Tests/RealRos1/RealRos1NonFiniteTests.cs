namespace RosSharp.Tests.RealRos1;

using System;
using System.Collections.Generic;
using System.IO;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using Sensor = RosSharp.RosBridgeClient.MessageTypes.Sensor;

// NaN and the infinities from a RosSocket to a rospy subscriber through the real ROS 1 bridge.
// Written as null (JSON has no such numbers), the real bridge refused every such scan in its
// message conversion and dropped it without a word; written as Python's bare words, they arrive.
[TestKind(Kind.RealRos)]
public class RealRos1NonFiniteTests
{
    // Prints READY once subscribed, then the ranges of the first scan as Python's repr of each.
    private const string Subscriber = """
        import sys, rospy
        from sensor_msgs.msg import LaserScan
        done = []
        def got(msg):
            if not done:
                done.append(1)
                print('RANGES ' + ' '.join(repr(r) for r in msg.ranges), flush=True)
                rospy.signal_shutdown('done')
        rospy.init_node('rossharp_nonfinite_listener', anonymous=True, disable_signals=True)
        rospy.Subscriber(sys.argv[1], LaserScan, got)
        print('READY', flush=True)
        rospy.spin()
        """;

    private readonly ITestOutputHelper output;

    public RealRos1NonFiniteTests(ITestOutputHelper output) => this.output = output;

    [RealRos1Theory(needsRig: true)]
    [InlineData("microsoft")]
    [InlineData("newtonsoft")]
    public async Task A_laser_scan_with_infinite_and_NaN_ranges_reaches_a_rospy_subscriber_with_every_value(string serializer)
    {
        string topic = UniqueName.For("/rossharp_nonfinite");
        string script = Path.Combine(Path.GetTempPath(), $"rossharp_nonfinite_{Guid.NewGuid():N}.py");
        await File.WriteAllTextAsync(script, Subscriber);
        try
        {
            var environment = new Dictionary<string, string>
            {
                ["ROS_MASTER_URI"] = Environment.GetEnvironmentVariable(RealRos1.MasterVariable) is { Length: > 0 } master ? master : "http://127.0.0.1:11311",
                ["ROS_HOSTNAME"] = "127.0.0.1",
                ["PYTHONPATH"] = Environment.GetEnvironmentVariable("PYTHONPATH") is { Length: > 0 } path ? path : "/tmp/real-ros1/gen/py",
            };
            await using ChildProcess listener = ChildProcess.Start("/usr/bin/python3", new[] { script, topic }, environment: environment);
            using var timeout = new CancellationTokenSource(TimeSpan.FromSeconds(40));
            Assert.Equal("READY", await listener.ReadLineAsync(timeout.Token));

            await using RosSocket publisher = await RealRos1.ConnectAsync(output, options => options with { Serializer = SerializerCases.ByName(serializer) });
            string id = publisher.Advertise<Sensor.LaserScan>(topic);
            var scan = new Sensor.LaserScan
            {
                header = { frame_id = "laser" },
                angle_min = -1,
                angle_max = 1,
                angle_increment = 0.5f,
                range_max = 30,
                ranges = new[] { float.PositiveInfinity, float.NegativeInfinity, float.NaN, 1.5f },
            };

            // Until the real bridge has wired its ROS publisher to the subscriber, publishes are lost.
            Task<string?> line = listener.ReadLineAsync(timeout.Token);
            int published = 0;
            while (!line.IsCompleted)
            {
                await publisher.PublishAsync(id, scan);
                published++;
                await Task.WhenAny(line, Task.Delay(200));
            }

            string? ranges;
            try
            {
                ranges = await line;
            }
            catch (OperationCanceledException)
            {
                ranges = null;
            }

            Assert.True(ranges is not null, $"none of {published} scans reached the rospy subscriber; it wrote: {listener.Error}");
            Assert.Equal("RANGES inf -inf nan 1.5", ranges);
        }
        finally
        {
            File.Delete(script);
        }
    }
}
