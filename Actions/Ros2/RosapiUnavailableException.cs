namespace RosSharp.RosBridgeClient.Actions.Ros2;

using System;

/// <summary>
/// Whether an action server is up cannot be known: rosapi, which the ROS 2 client asks
/// (<c>/rosapi/action_servers</c>), did not answer or answered with a failure — most often
/// because no rosapi node runs beside the bridge. A goal may still reach a server, but if none
/// serves the action, the real ROS 2 bridge never answers it: bound the wait for its result.
/// </summary>
public sealed class RosapiUnavailableException : Exception
{
    /// <summary>Creates the exception for <paramref name="actionName"/>; <paramref name="reason"/> says what rosapi did.</summary>
    public RosapiUnavailableException(string actionName, string reason, Exception? innerException = null)
        : base($"cannot know whether action {actionName} has a server: rosapi is not answering ({reason})", innerException)
    {
        ActionName = actionName;
        Reason = reason;
    }

    /// <summary>The action that was asked about.</summary>
    public string ActionName { get; }

    /// <summary>What rosapi did instead of answering: the bridge's refusal text, or that it did not answer in time.</summary>
    public string Reason { get; }
}
