namespace RosSharp.Bridge;

/// <summary>What became of a message handed to a <see cref="SendQueue"/>.</summary>
internal enum SendOutcome
{
    /// <summary>Queued.</summary>
    Queued,

    /// <summary>Queued, and older messages of its lane were dropped to make room or keep its <c>queue_length</c>.</summary>
    QueuedAfterDropping,

    /// <summary>Not queued: the queue is backed up and its lane had nothing older to give up.</summary>
    Dropped,

    /// <summary>Not queued: the connection is closing.</summary>
    Closed,

    /// <summary>Not queued: messages that must not be dropped fill their allowance already.</summary>
    Overflow,
}
