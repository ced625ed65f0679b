// The ROS# publisher of the e2e benchmark: a plain loop of Publish calls through a rosbridge
// server, as a ROS# user writes it (a RosSocket on ROS#'s WebSocketNetProtocol with its default
// serializer, Advertise, then Publish in a for loop). The benchmark's own plain WebSocket
// subscriber counts what arrives. Built only by the benchmark, against ROS#'s own sources.
// Usage: RosSharpPeer <ws-uri> <topic> <string|image> <bytes> <total>
// Prints {"sent": <total>, "loop_ms": <ms>, "peak_working_set": <bytes>} once every Publish call has returned, then stays
// connected until it is ended, so nothing still queued is cut off.
using System;
using System.Diagnostics;
using System.Globalization;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using Image = RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using RosString = RosSharp.RosBridgeClient.MessageTypes.Std.String;

public static class Peer
{
    public static async Task<int> Main(string[] args)
    {
        if (args.Length != 5)
        {
            Console.Error.WriteLine("usage: RosSharpPeer <ws-uri> <topic> <string|image> <bytes> <total>");
            return 2;
        }

        string uri = args[0], topic = args[1];
        bool image = args[2] == "image";
        int bytes = int.Parse(args[3], CultureInfo.InvariantCulture);
        int total = int.Parse(args[4], CultureInfo.InvariantCulture);

        var protocol = new WebSocketNetProtocol(uri);
        var connected = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        protocol.OnConnected += (_, _) => connected.TrySetResult(true);
        var socket = new RosSocket(protocol);
        // As ROS#'s Unity RosConnector does (and roslibjs's peer, on 'connection'): publish once connected.
        if (await Task.WhenAny(connected.Task, Task.Delay(TimeSpan.FromSeconds(20))) != connected.Task)
        {
            Console.Error.WriteLine("cannot connect to " + uri);
            return 1;
        }

        var clock = Stopwatch.StartNew();
        if (image)
        {
            string id = socket.Advertise<Image>(topic);
            var pixels = new byte[bytes];
            Array.Fill(pixels, (byte)7);
            var message = new Image { height = (uint)(bytes / 1024), width = 1024, encoding = "mono8", step = 1024, data = pixels };
            for (int i = 0; i < total; i++)
            {
                socket.Publish(id, message);
            }
        }
        else
        {
            string id = socket.Advertise<RosString>(topic);
            var message = new RosString(new string('x', bytes));
            for (int i = 0; i < total; i++)
            {
                socket.Publish(id, message);
            }
        }

        double loop = clock.Elapsed.TotalMilliseconds;
        // Publish only queues (WebSocketNetProtocol's channel is unbounded), so at this point the
        // queue holds what has not gone out yet, and the peak so far is about the run's peak.
        long peak = Process.GetCurrentProcess().PeakWorkingSet64;
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{{\"sent\": {total}, \"loop_ms\": {loop:0}, \"peak_working_set\": {peak}}}"));
        await Task.Delay(Timeout.Infinite);
        return 0;
    }
}
