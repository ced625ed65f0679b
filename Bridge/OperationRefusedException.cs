namespace RosSharp.Bridge;

using System;

/// <summary>
/// An operation from a client that the bridge cannot carry out: malformed, mistyped, or in
/// conflict with what other clients set up. The dispatcher turns it into a <c>status</c> message
/// to that client, which stays connected.
/// </summary>
internal sealed class OperationRefusedException : Exception
{
    public OperationRefusedException(string message)
        : this(StatusLevel.Error, message)
    {
    }

    public OperationRefusedException(StatusLevel level, string message)
        : base(message)
    {
        Level = level;
    }

    /// <summary>How serious the refusal is: <c>error</c> for a broken request, <c>warning</c> for one that changes nothing.</summary>
    public StatusLevel Level { get; }
}
