namespace RosSharp.Tests.SourceGeneratorConsumer;

using RosSharp.RosBridgeClient.MessageTypes.RossharpConsumer;
using RosSharp.RosBridgeClient.MessageTypes.RossharpLegacy;

/// <summary>Code written against the generated classes: it compiles only if the generator ran.</summary>
public static class Readings
{
    /// <summary>A reading of 1.5 cm from two samples.</summary>
    public static Reading Sample() => new(1.5, "cm", new[] { 14, 16 });

    /// <summary>A goal of the generated ROS 2 action.</summary>
    public static CountdownGoal Goal(int from) => new() { from = from };

    /// <summary>A ROS 1 message, with its constant.</summary>
    public static Legacy Labelled(string label) => new() { label = label };

    /// <summary>The ROS 1 message's constant.</summary>
    public const byte Level = Legacy.LEVEL;
}
