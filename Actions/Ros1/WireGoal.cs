namespace RosSharp.RosBridgeClient.Actions.Ros1;

using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

/// <summary>
/// <c>pkg/FooActionGoal</c> for any goal type: the same fields, hence the same JSON, as the
/// generated class; the type name travels with the advertisement, not in the class.
/// </summary>
internal sealed class WireGoal<TGoal> : ActionGoal<TGoal>
    where TGoal : Message, new()
{
}
