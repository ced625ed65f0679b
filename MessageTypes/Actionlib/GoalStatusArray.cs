namespace RosSharp.RosBridgeClient.MessageTypes.Actionlib;

using RosSharp.RosBridgeClient;

/// <summary>The status of every goal an actionlib server tracks, published on <c>&lt;action&gt;/status</c>.</summary>
public class GoalStatusArray : Message
{
    /// <summary>The ROS type name.</summary>
    public const string RosMessageName = "actionlib_msgs/GoalStatusArray";

    /// <summary>When the array was published.</summary>
    public Std.Header header { get; set; } = new Std.Header();

    /// <summary>Every goal the server tracks.</summary>
    public GoalStatus[] status_list { get; set; } = System.Array.Empty<GoalStatus>();
}
