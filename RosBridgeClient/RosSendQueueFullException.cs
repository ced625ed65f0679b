namespace RosSharp.RosBridgeClient;

using System;

/// <summary>
/// A publish was refused because the socket is reconnecting and <see cref="ReconnectOptions.MaxQueuedPublishes"/>
/// messages already wait for the new connection. Nothing already queued was dropped.
/// </summary>
public sealed class RosSendQueueFullException : Exception
{
    /// <summary>Creates the exception for a queue of <paramref name="limit"/> messages.</summary>
    public RosSendQueueFullException(int limit)
        : base($"{limit} messages already wait for the connection to rosbridge to come back; this one was not queued.")
    {
        Limit = limit;
    }

    /// <summary>The queue's limit, <see cref="ReconnectOptions.MaxQueuedPublishes"/>.</summary>
    public int Limit { get; }
}
