namespace RosSharp.RosBridgeClient.Actions.Ros1;

/// <summary>A cancel for a goal not seen yet: its id, its stamp (nanoseconds since the epoch) and when (the core's clock) it came.</summary>
internal sealed record RememberedCancel(string Id, long Stamp, long At);
