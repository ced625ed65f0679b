namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 feedback as rosbridge's <c>action_feedback</c> carries it.</summary>
public abstract class ActionFeedback<TFeedback> : Message
    where TFeedback : Message, new()
{
    /// <summary>The goal's id.</summary>
    public string id { get; set; } = "";

    /// <summary>The action's name.</summary>
    public string action { get; set; } = "";

    /// <summary>The feedback.</summary>
    public TFeedback values { get; set; } = new TFeedback();
}
