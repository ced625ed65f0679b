namespace RosSharp.RosBridgeClient.Actions.Ros1;

using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

/// <summary><c>pkg/FooActionFeedback</c> for any feedback type (see <see cref="WireGoal{TGoal}"/>).</summary>
internal sealed class WireFeedback<TFeedback> : ActionFeedback<TFeedback>
    where TFeedback : Message, new()
{
}
