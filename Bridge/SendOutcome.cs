namespace RosSharp.Bridge;

/// <summary>What became of a message handed to a <see cref="SendQueue"/>.</summary>
internal enum SendOutcome
{
    /// <summary>Queued.</summary>
    Queued,

    /// <summary>Queued, and older topic messages were dropped to make room.</summary>
    QueuedAfterDropping,

    /// <summary>Not queued: the connection is closing.</summary>
    Closed,

    /// <summary>Not queued: too many messages that must not be dropped wait already.</summary>
    Overflow,
}
