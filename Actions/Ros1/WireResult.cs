namespace RosSharp.RosBridgeClient.Actions.Ros1;

using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

/// <summary><c>pkg/FooActionResult</c> for any result type (see <see cref="WireGoal{TGoal}"/>).</summary>
internal sealed class WireResult<TResult> : ActionResult<TResult>
    where TResult : Message, new()
{
}
