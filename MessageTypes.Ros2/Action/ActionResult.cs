namespace RosSharp.RosBridgeClient.MessageTypes.Action;

using RosSharp.RosBridgeClient;

/// <summary>A ROS 2 result as rosbridge's <c>action_result</c> carries it.</summary>
public abstract class ActionResult<TResult> : Message
    where TResult : Message, new()
{
    /// <summary>The goal's id.</summary>
    public string id { get; set; } = "";

    /// <summary>The action's name.</summary>
    public string action { get; set; } = "";

    /// <summary>The result.</summary>
    public TResult values { get; set; } = new TResult();

    /// <summary>The terminal <see cref="GoalStatus"/> code.</summary>
    public sbyte status { get; set; }

    /// <summary>rosbridge's flag: <c>true</c> when a result arrived (also canceled and aborted goals).</summary>
    public bool result { get; set; }
}
