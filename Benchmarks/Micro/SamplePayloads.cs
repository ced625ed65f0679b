namespace RosSharp.Benchmarks.Micro;

extern alias ros2;

using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using RosSharp.RosBridgeClient.Operations;
using Ros2Image = ros2::RosSharp.RosBridgeClient.MessageTypes.Sensor.Image;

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
}
