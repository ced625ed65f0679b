namespace RosSharp.Benchmarks.Micro;

extern alias ros2;

using System;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.RosBridgeClient.Operations;
using Ros2Header = ros2::RosSharp.RosBridgeClient.MessageTypes.Std.Header;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;
using Ros2LaserScan = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.LaserScan;
using Ros2PointCloud2 = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.PointCloud2;
using Ros2PointField = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.PointField;
using Ros2Time = ros2::RosSharp.RosBridgeClient.MessageTypes.BuiltinInterfaces.Time;

/// <summary>The envelopes the micro benchmarks and the end-to-end runs send: the same shapes a robot sends.</summary>
public static class SamplePayloads
{
    /// <summary>A publish of a feedback with <paramref name="length"/> terms (wrapping past int32, as only the size matters here).</summary>
    public static Publication FibonacciFeedback(int length)
    {
        var terms = new int[length];
        terms[0] = 0;
        if (length > 1)
        {
            terms[1] = 1;
        }

        for (int i = 2; i < length; i++)
        {
            terms[i] = unchecked(terms[i - 1] + terms[i - 2]);
        }

        return new Publication { id = "advertise:/fibonacci/feedback:1", topic = "/fibonacci/feedback", msg = new FibonacciFeedback { partial_sequence = terms } };
    }

    /// <summary>A mono8 image whose pixel data is <paramref name="bytes"/> long.</summary>
    public static Ros2Image Image(int bytes)
    {
        var data = new byte[bytes];
        for (int i = 0; i < data.Length; i++)
        {
            data[i] = (byte)(i * 31);
        }

        const uint width = 1024;
        return new Ros2Image
        {
            height = (uint)(bytes / width),
            width = width,
            encoding = "mono8",
            step = width,
            data = data,
        };
    }

    /// <summary>A publish of <see cref="Image"/>.</summary>
    public static Publication ImagePublication(int bytes) =>
        new() { id = "advertise:/camera/image:1", topic = "/camera/image", msg = Image(bytes) };

    /// <summary>A ROS 2 goal request as the action client sends it.</summary>
    public static ActionGoalRequest SendActionGoal() => new()
    {
        id = "send_action_goal:/fibonacci:1",
        action = "/fibonacci",
        action_type = "action_tutorials_interfaces/action/Fibonacci",
        args = new FibonacciGoal { order = 10 },
        feedback = true,
    };

    /// <summary>
    /// A depth camera's organized cloud, <paramref name="width"/> × <paramref name="height"/> points
    /// of x, y, z and rgb as float32 (16 bytes a point): 640 × 480 is 4,915,200 bytes of data,
    /// about 6.5 MB of base64 on the wire.
    /// </summary>
    public static Ros2PointCloud2 PointCloud(uint width, uint height)
    {
        const uint pointStep = 16;
        var data = new byte[checked((int)(width * height * pointStep))];
        for (int i = 0; i < data.Length; i++)
        {
            data[i] = (byte)((i * 131) ^ (i >> 9));
        }

        return new Ros2PointCloud2
        {
            header = new Ros2Header { stamp = new Ros2Time { sec = 1_766_224_800, nanosec = 123_456_789 }, frame_id = "camera_depth_optical_frame" },
            height = height,
            width = width,
            fields = new[]
            {
                new Ros2PointField { name = "x", offset = 0, datatype = Ros2PointField.FLOAT32, count = 1 },
                new Ros2PointField { name = "y", offset = 4, datatype = Ros2PointField.FLOAT32, count = 1 },
                new Ros2PointField { name = "z", offset = 8, datatype = Ros2PointField.FLOAT32, count = 1 },
                new Ros2PointField { name = "rgb", offset = 12, datatype = Ros2PointField.FLOAT32, count = 1 },
            },
            is_bigendian = false,
            point_step = pointStep,
            row_step = width * pointStep,
            data = data,
            is_dense = true,
        };
    }

    /// <summary>A publish of <see cref="PointCloud"/>.</summary>
    public static Publication PointCloudPublication(uint width, uint height) =>
        new() { id = "advertise:/camera/depth/points:1", topic = "/camera/depth/points", msg = PointCloud(width, height) };

    /// <summary>
    /// A 270° lidar scan of <paramref name="beams"/> ranges and as many intensities (1,080 is a
    /// common 0.25° scanner), with values that need all of a float32's digits, as measured ones do,
    /// and some beams without a return.
    /// </summary>
    public static Ros2LaserScan LaserScan(int beams)
    {
        var ranges = new float[beams];
        var intensities = new float[beams];
        for (int i = 0; i < beams; i++)
        {
            // Every 60th beam has no return: +inf, which goes out as null, as rosbridge writes it.
            ranges[i] = i % 60 == 59 ? float.PositiveInfinity : 0.5f + (float)((i * 7919 % 3001) / 257.0);
            intensities[i] = (float)((i * 104729 % 10007) / 9.7);
        }

        const float fieldOfView = 3 * MathF.PI / 2;
        return new Ros2LaserScan
        {
            header = new Ros2Header { stamp = new Ros2Time { sec = 1_766_224_800, nanosec = 987_654_321 }, frame_id = "laser" },
            angle_min = -fieldOfView / 2,
            angle_max = fieldOfView / 2,
            angle_increment = fieldOfView / beams,
            time_increment = 1f / 40 / beams,
            scan_time = 1f / 40,
            range_min = 0.05f,
            range_max = 30f,
            ranges = ranges,
            intensities = intensities,
        };
    }

    /// <summary>A publish of <see cref="LaserScan"/>.</summary>
    public static Publication LaserScanPublication(int beams) =>
        new() { id = "advertise:/scan:1", topic = "/scan", msg = LaserScan(beams) };
}
