namespace RosSharp.Bridge.Types;

/// <summary>The goal, result and feedback of a ROS 2 action type the bridge has a definition for.</summary>
internal sealed record ActionTypes(MessageConformer Goal, MessageConformer Result, MessageConformer Feedback);
