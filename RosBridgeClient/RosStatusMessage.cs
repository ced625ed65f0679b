namespace RosSharp.RosBridgeClient;

/// <summary>A <c>status</c> message from the bridge: how an earlier operation went.</summary>
/// <param name="Level"><c>info</c>, <c>warning</c>, <c>error</c> or <c>none</c>.</param>
/// <param name="Text">The bridge's text.</param>
/// <param name="Id">The id of the operation it concerns, when the bridge names one.</param>
public sealed record RosStatusMessage(string Level, string Text, string? Id);
