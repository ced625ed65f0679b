namespace RosSharp.RosBridgeClient.Internal;

using System;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>A subscription a socket made: <see cref="Deliver"/> queues a message for its handler until it ends.</summary>
internal sealed class TopicSubscriber
{
    private readonly Action<MessagePayload> deliver;

    public TopicSubscriber(string id, string topic, bool raw, Action<MessagePayload> deliver)
    {
        Id = id;
        Topic = topic;
        Raw = raw;
        this.deliver = deliver;
    }

    /// <summary>Whether this subscription asked for cbor-raw.</summary>
    public bool Raw { get; }

    public string Id { get; }

    public string Topic { get; }

    public volatile bool Active = true;

    public void Deliver(MessagePayload payload)
    {
        if (Active)
        {
            deliver(payload);
        }
    }
}
