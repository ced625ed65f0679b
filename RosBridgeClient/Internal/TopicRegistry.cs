namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Collections.Concurrent;
using System.Diagnostics.CodeAnalysis;
using System.Linq;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// A socket's topics: its advertisements by id, its subscriptions by id and by topic. The receive
/// loop reads the per-topic arrays without a lock; they are replaced, never changed, under one.
/// </summary>
internal sealed class TopicRegistry
{
    private readonly ConcurrentDictionary<string, TopicPublisher> publishers = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, TopicSubscriber> subscribersById = new(StringComparer.Ordinal);

    // Guards the read-copy-replace of a topic's array, so two subscribes to one topic keep both.
    private readonly object topicLock = new();
    private readonly ConcurrentDictionary<string, TopicSubscriber[]> subscribersByTopic = new(StringComparer.Ordinal);

    public void AddPublisher(string id, TopicPublisher publisher) => publishers[id] = publisher;

    /// <summary>The advertisement <paramref name="id"/> names; <c>false</c> for a <c>null</c> or unknown id.</summary>
    public bool TryGetPublisher(string? id, [NotNullWhen(true)] out TopicPublisher? publisher)
    {
        publisher = null;
        return id is not null && publishers.TryGetValue(id, out publisher);
    }

    public bool TryRemovePublisher(string? id, [NotNullWhen(true)] out TopicPublisher? publisher)
    {
        publisher = null;
        return id is not null && publishers.TryRemove(id, out publisher);
    }

    /// <summary>Whether the subscription <paramref name="id"/> is still in place.</summary>
    public bool IsSubscribed(string id) => subscribersById.ContainsKey(id);

    /// <summary>Adds a subscription to its topic.</summary>
    /// <exception cref="InvalidOperationException">The topic has subscriptions here that differ in asking for cbor-raw.</exception>
    public void AddSubscriber(TopicSubscriber subscriber)
    {
        lock (topicLock)
        {
            TopicSubscriber[]? existing = subscribersByTopic.TryGetValue(subscriber.Topic, out TopicSubscriber[]? found) ? found : null;
            if (existing is not null && existing.Any(s => s.Raw != subscriber.Raw))
            {
                // rosbridge applies the strongest compression among one client's subscriptions to a
                // topic to all of them, so raw bytes and decoded messages cannot both be had.
                throw new InvalidOperationException($"{subscriber.Topic} already has subscriptions {(subscriber.Raw ? "without" : "with")} cbor-raw on this socket; rosbridge would send all of them the same form.");
            }

            subscribersById[subscriber.Id] = subscriber;
            subscribersByTopic[subscriber.Topic] = existing is null ? new[] { subscriber } : existing.Append(subscriber).ToArray();
        }
    }

    /// <summary>Removes the subscription <paramref name="id"/> and stops its deliveries; <c>null</c> when there is none.</summary>
    public TopicSubscriber? RemoveSubscriber(string? id)
    {
        if (id is null || !subscribersById.TryRemove(id, out TopicSubscriber? subscriber))
        {
            return null;
        }

        subscriber.Active = false;
        lock (topicLock)
        {
            TopicSubscriber[] rest = subscribersByTopic.TryGetValue(subscriber.Topic, out TopicSubscriber[]? existing)
                ? existing.Where(s => s != subscriber).ToArray()
                : Array.Empty<TopicSubscriber>();
            if (rest.Length == 0)
            {
                subscribersByTopic.TryRemove(subscriber.Topic, out _);
            }
            else
            {
                subscribersByTopic[subscriber.Topic] = rest;
            }
        }

        return subscriber;
    }

    /// <summary>The subscriptions to <paramref name="topic"/>, for the receive loop.</summary>
    public bool TryGetSubscribers(string topic, [NotNullWhen(true)] out TopicSubscriber[]? subscribers) =>
        subscribersByTopic.TryGetValue(topic, out subscribers);
}
