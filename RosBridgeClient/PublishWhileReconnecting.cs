namespace RosSharp.RosBridgeClient;

/// <summary>What a publish does while its <see cref="RosSocket"/> is reconnecting.</summary>
public enum PublishWhileReconnecting
{
    /// <summary>It waits for the new connection, within <see cref="ReconnectOptions.MaxQueuedPublishes"/>; beyond that it fails with <see cref="RosSendQueueFullException"/>.</summary>
    Queue,

    /// <summary>It fails at once with <see cref="RosConnectionException"/>.</summary>
    Refuse,
}
