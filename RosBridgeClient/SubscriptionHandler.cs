namespace RosSharp.RosBridgeClient;

/// <summary>Receives the messages of a subscription, one at a time, never on the socket's receive loop.</summary>
/// <typeparam name="T">The message type.</typeparam>
/// <param name="message">The message.</param>
public delegate void SubscriptionHandler<in T>(T message)
    where T : Message;
