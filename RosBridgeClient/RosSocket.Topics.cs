namespace RosSharp.RosBridgeClient;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

// Topics: advertise, publish, unadvertise, subscribe, unsubscribe.
public sealed partial class RosSocket
{
    private readonly ConcurrentDictionary<string, Publisher> publishers = new(StringComparer.Ordinal);
    private readonly ConcurrentDictionary<string, TopicSubscriber> subscribersById = new(StringComparer.Ordinal);
    private readonly object topicLock = new();
    private readonly ConcurrentDictionary<string, TopicSubscriber[]> subscribersByTopic = new(StringComparer.Ordinal);

    /// <summary>Announces that this socket publishes <typeparamref name="T"/> on <paramref name="topic"/>.</summary>
    /// <param name="topic">The topic.</param>
    /// <param name="latch">Whether the bridge keeps the last message for late subscribers.</param>
    /// <param name="queueSize">
    /// The queue of the ROS publisher the bridge creates; <c>null</c> sends none, and the bridge
    /// uses its own (100 in rosbridge_server). A small queue loses messages published in a burst.
    /// </param>
    /// <returns>The publication id that <see cref="Publish"/> and <see cref="Unadvertise"/> take.</returns>
    public string Advertise<T>(string topic, bool latch = false, int? queueSize = null)
        where T : Message =>
        Advertise(topic, Message.GetRosMessageName<T>(), latch, queueSize);

    /// <summary>Announces that this socket publishes messages of the ROS type <paramref name="type"/> on <paramref name="topic"/>.</summary>
    /// <param name="topic">The topic.</param>
    /// <param name="type">The ROS message type name.</param>
    /// <param name="latch">Whether the bridge keeps the last message for late subscribers.</param>
    /// <param name="queueSize">As for <see cref="Advertise{T}(string, bool, int?)"/>: <c>null</c> leaves it to the bridge.</param>
    /// <returns>The publication id that <see cref="Publish"/> and <see cref="Unadvertise"/> take.</returns>
    public string Advertise(string topic, string type, bool latch = false, int? queueSize = null)
    {
        RequireName(topic, nameof(topic));
        RequireName(type, nameof(type));
        string id = NextId("advertise", topic);
        publishers[id] = new Publisher(topic, type);
        Announce(id, new Advertisement { id = id, topic = topic, type = type, latch = latch ? true : null, queue_size = queueSize });
        return id;
    }

    /// <summary>Publishes <paramref name="message"/> under an advertisement made with <see cref="Advertise{T}"/>.</summary>
    /// <exception cref="ArgumentException">The id is not an advertisement of this socket.</exception>
    public void Publish(string id, Message message) => _ = PublishAsync(id, message);

    /// <summary>Publishes <paramref name="message"/>; the task completes when it has been written to the connection.</summary>
    /// <exception cref="ArgumentException">The id is not an advertisement of this socket.</exception>
    /// <exception cref="RosConnectionException">The socket is closed.</exception>
    public Task PublishAsync(string id, Message message, CancellationToken cancellationToken = default)
    {
        cancellationToken.ThrowIfCancellationRequested();
        return PublishAsync(id, message, wanted: null);
    }

    /// <summary>
    /// Publishes <paramref name="message"/> unless <paramref name="wanted"/>, asked just before it
    /// is written, says no: a ROS 1 goal that ended while it waited in the queue (it was caught by
    /// a break) must not reach the next connection.
    /// </summary>
    internal Task PublishAsync(string id, Message message, Func<bool>? wanted)
    {
        if (message is null)
        {
            throw new ArgumentNullException(nameof(message));
        }

        if (id is null || !publishers.TryGetValue(id, out Publisher? publisher))
        {
            throw new ArgumentException($"'{id}' is not an advertisement of this socket; call Advertise first.", nameof(id));
        }

        // The advertisement id is this socket's handle; on the wire each message gets its own
        // id, so a bridge's status about one publish names that publish (ROSBRIDGE-NOTES §1).
        byte[] bytes = serializer.Serialize(new Publication { id = NextId("publish", publisher.Topic), topic = publisher.Topic, msg = message });
        return SendRaw(bytes, track: true, publish: true, wanted: wanted);
    }

    /// <summary>Withdraws an advertisement.</summary>
    public void Unadvertise(string id)
    {
        if (id is not null && publishers.TryRemove(id, out Publisher? publisher))
        {
            Withdraw(id);
            // rosbridge_server removes only the advertisement whose id this names: any other id
            // would leave the ROS publisher in place.
            _ = Send(new Unadvertisement { id = id, topic = publisher.Topic }, track: false);
        }
    }

    /// <summary>
    /// Subscribes to <paramref name="topic"/>. <paramref name="handler"/> receives each message in
    /// order, on its own queue, never on the receive loop; if it throws, the error is logged and
    /// delivery goes on. It gets only messages: a <c>publish</c> whose <c>msg</c> is missing,
    /// <c>null</c>, not an object or does not fit <typeparamref name="T"/> is logged (naming the
    /// subscription, topic and why) and skipped.
    /// </summary>
    /// <param name="topic">The topic.</param>
    /// <param name="handler">Receives each message, in order, off the receive loop.</param>
    /// <param name="throttle_rate">The least time between two messages, in milliseconds (0: no limit).</param>
    /// <param name="queue_length">
    /// How many messages the bridge holds for this subscription when they come faster than it
    /// sends; older ones are dropped. 0 (the default) keeps them all.
    /// </param>
    /// <param name="fragment_size">The largest message the bridge should send whole.</param>
    /// <param name="compression"><c>none</c>, <c>png</c> or <c>cbor</c>: how the bridge encodes the messages, as for the overload that names the type; for <c>cbor-raw</c> use that overload, since <see cref="SerializedMessage"/> stands for any type.</param>
    /// <param name="ensureThreadSafety">
    /// ROS#'s switch to run the handler under a lock, so two receive threads never run it at
    /// once. Here it changes nothing: each subscription's handler always runs on its own serial
    /// queue, one message at a time. Accepted so ROS# calls compile.
    /// </param>
    /// <returns>The subscription id that <see cref="Unsubscribe"/> takes.</returns>
    public string Subscribe<T>(string topic, SubscriptionHandler<T> handler, int throttle_rate = 0, int queue_length = 0, int fragment_size = int.MaxValue, string compression = "none", bool ensureThreadSafety = false)
        where T : Message =>
        Subscribe(topic, Message.GetRosMessageName<T>(), handler, throttle_rate, queue_length, fragment_size, compression);

    /// <summary>
    /// Subscribes to <paramref name="topic"/>, naming the ROS type explicitly (for generic message
    /// classes that declare no <c>RosMessageName</c>). Delivery is as for <see cref="Subscribe{T}(string, SubscriptionHandler{T}, int, int, int, string, bool)"/>.
    /// </summary>
    /// <param name="topic">The topic.</param>
    /// <param name="type">The ROS message type name.</param>
    /// <param name="handler">Receives each message, in order, off the receive loop.</param>
    /// <param name="throttle_rate">The least time between two messages, in milliseconds (0: no limit).</param>
    /// <param name="queue_length">How many messages the bridge holds when they come faster than it sends; older ones are dropped. 0 (the default) keeps them all.</param>
    /// <param name="fragment_size">The largest message the bridge should send whole.</param>
    /// <param name="compression">
    /// How the bridge encodes the messages: <c>none</c> (JSON text), <c>png</c> (the JSON packed
    /// into a PNG), <c>cbor</c> (a binary CBOR frame; <c>uint8[]</c> and numeric arrays travel as
    /// raw bytes, the cheapest form for images and point clouds) or <c>cbor-raw</c> (the
    /// ROS-serialized bytes; then <typeparamref name="T"/> must be <see cref="SerializedMessage"/>).
    /// The handler gets the same message whichever of the first three is used.
    /// </param>
    /// <param name="queue">
    /// The queue the handler runs on; by default one of its own. Subscriptions that share a queue
    /// see their messages in the order they arrived on the connection, across topics — actionlib's
    /// status, feedback and result, or goal and cancel, must not overtake one another.
    /// </param>
    /// <returns>The subscription id that <see cref="Unsubscribe"/> takes.</returns>
    public string Subscribe<T>(string topic, string type, SubscriptionHandler<T> handler, int throttle_rate = 0, int queue_length = 0, int fragment_size = int.MaxValue, string compression = "none", SerialQueue? queue = null)
        where T : Message
    {
        RequireName(topic, nameof(topic));
        RequireName(type, nameof(type));
        if (handler is null)
        {
            throw new ArgumentNullException(nameof(handler));
        }

        compression ??= "none";
        if (!IsCompression(compression))
        {
            throw new NotSupportedException($"Compression '{compression}' is not one rosbridge knows; use none, png, cbor or cbor-raw.");
        }

        bool raw = compression == "cbor-raw";
        if (raw != (typeof(T) == typeof(SerializedMessage)))
        {
            throw new ArgumentException(
                raw
                    ? $"With compression cbor-raw the bridge sends the serialized bytes, not a {typeof(T).Name}; subscribe with SerializedMessage."
                    : "A SerializedMessage comes only with compression cbor-raw.",
                nameof(compression));
        }

        string id = NextId("subscribe", topic);
        queue ??= new SerialQueue(log, $"subscription {id}");
        var subscriber = new TopicSubscriber(id, topic, raw, payload => queue.Post(() =>
        {
            // Checked when the handler would run, so nothing arrives after Unsubscribe returns.
            if (subscribersById.ContainsKey(id) && Decode<T>(payload, id, topic) is { } decoded)
            {
                handler(decoded);
            }
        }));
        lock (topicLock)
        {
            TopicSubscriber[]? existing = subscribersByTopic.TryGetValue(topic, out TopicSubscriber[]? found) ? found : null;
            if (existing is not null && existing.Any(s => s.Raw != raw))
            {
                // rosbridge applies the strongest compression among one client's subscriptions to a
                // topic to all of them, so raw bytes and decoded messages cannot both be had.
                throw new InvalidOperationException($"{topic} already has subscriptions {(raw ? "without" : "with")} cbor-raw on this socket; rosbridge would send all of them the same form.");
            }

            subscribersById[id] = subscriber;
            subscribersByTopic[topic] = existing is null ? new[] { subscriber } : existing.Append(subscriber).ToArray();
        }

        Announce(
            id,
            new Subscription
            {
                id = id,
                topic = topic,
                type = type,
                throttle_rate = throttle_rate,
                queue_length = queue_length,
                fragment_size = fragment_size == int.MaxValue ? null : fragment_size,
                compression = compression,
            });
        return id;
    }

    /// <summary>Ends a subscription; messages already queued for it are not delivered.</summary>
    public void Unsubscribe(string id)
    {
        if (id is null || !subscribersById.TryRemove(id, out TopicSubscriber? subscriber))
        {
            return;
        }

        subscriber.Active = false;
        Withdraw(id);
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

        _ = Send(new Unsubscription { id = id, topic = subscriber.Topic }, track: false);
    }

    private static void RequireName(string name, string parameter)
    {
        if (string.IsNullOrWhiteSpace(name))
        {
            throw new ArgumentException("A name is required.", parameter);
        }
    }

    /// <summary>
    /// The message in <paramref name="payload"/>, or <c>null</c> (logged, naming the subscription,
    /// topic and why) when it is no message of <typeparamref name="T"/>: a handler gets only
    /// messages. <c>{}</c> is one, of defaults, as rosbridge fills a message's missing fields.
    /// </summary>
    private T? Decode<T>(MessagePayload payload, string id, string topic)
        where T : Message
    {
        if (payload.Kind != FieldKind.Object)
        {
            log.WarnRepeated("Skipped a publish whose msg is not an object", $"Skipped a message on {topic} for subscription {id}: its 'msg' is JSON {payload.Kind}, not an object; the handler was not called.");
            return null;
        }

        try
        {
            return payload.Deserialize<T>();
        }
        catch (RosSerializationException e)
        {
            log.WarnRepeated("Skipped a publish whose msg does not fit", $"Skipped a message on {topic} for subscription {id}: {e.Message.TrimEnd('.')}; the handler was not called.");
            return null;
        }
    }

    private void OnPublish(IncomingMessage message)
    {
        string? topic = message.GetString("topic");
        if (topic is null)
        {
            log.WarnRepeated("Skipped a publish without a topic", "Skipped a publish without a string 'topic'.");
            return;
        }

        if (!subscribersByTopic.TryGetValue(topic, out TopicSubscriber[]? subscribers))
        {
            log.Debug($"Skipped a message on {topic}, which has no subscription here.");
            return;
        }

        if (message.GetPayload("msg") is not { } payload)
        {
            log.WarnRepeated("Skipped a publish without a msg", $"Skipped a publish on {topic} without a 'msg'; subscription {string.Join(", ", subscribers.Select(s => s.Id))} did not get it.");
            return;
        }

        foreach (TopicSubscriber subscriber in subscribers)
        {
            subscriber.Deliver(payload);
        }
    }

    private sealed class Publisher
    {
        public Publisher(string topic, string type)
        {
            Topic = topic;
            Type = type;
        }

        public string Topic { get; }

        public string Type { get; }
    }

    private sealed class TopicSubscriber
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
}
