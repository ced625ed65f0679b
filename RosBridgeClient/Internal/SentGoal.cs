namespace RosSharp.RosBridgeClient.Internal;

using System;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>A ROS 2 goal sent from a socket: where its feedback, its result, or the reason it was lost go.</summary>
internal sealed class SentGoal
{
    public SentGoal(string action, Action<MessagePayload> feedback, Action<IncomingMessage> result, Action<string> lost)
    {
        Action = action;
        Feedback = feedback;
        Result = result;
        Lost = lost;
    }

    public string Action { get; }

    public Action<MessagePayload> Feedback { get; }

    public Action<IncomingMessage> Result { get; }

    public Action<string> Lost { get; }
}
