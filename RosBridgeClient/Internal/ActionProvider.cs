namespace RosSharp.RosBridgeClient.Internal;

using System;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>A ROS 2 action a socket offers: <see cref="Goal"/> and <see cref="Cancel"/> queue what arrives for its callbacks.</summary>
internal sealed class ActionProvider
{
    public ActionProvider(string type, Action<IncomingMessage> goal, Action<string> cancel)
    {
        Type = type;
        Goal = goal;
        Cancel = cancel;
    }

    public string Type { get; }

    public Action<IncomingMessage> Goal { get; }

    public Action<string> Cancel { get; }
}
