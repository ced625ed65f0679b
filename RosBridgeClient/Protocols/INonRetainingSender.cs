namespace RosSharp.RosBridgeClient.Protocols;

/// <summary>
/// An optional capability of an <see cref="IProtocol"/>: once the task of a send has completed,
/// the transport keeps no reference to the bytes it was given (it has written or copied them).
/// A <see cref="RosSocket"/> then serializes publishes into arrays rented from a pool and returns
/// them as soon as they are sent, so a stream of large messages leaves no garbage behind; a
/// transport that does not implement this gets an array of its own for every message, which it
/// may keep, as before.
/// </summary>
/// <remarks>
/// This holds for <see cref="IProtocol.SendAsync"/> and, when implemented,
/// <see cref="IBatchingSender.SendAsync"/>, whichever way the task completes (a held message must
/// have been copied). <see cref="WebSocketNetProtocol"/> and <see cref="WebSocketSharpProtocol"/> implement it.
/// </remarks>
public interface INonRetainingSender
{
}
