namespace RosSharp.Bridge;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using RosSharp.Bridge.Compression;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Topics among the bridge's clients: who advertises, who subscribes, each topic's type and its
/// latched messages. A publish is serialized once and queued, in the publisher's order, to every
/// client subscribed to the topic — the publisher itself included. A message of a type the bridge
/// has a definition for is checked and completed first (<see cref="TypeRegistry"/>), as rosbridge
/// does when it fills a ROS message from JSON.
/// </summary>
/// <remarks>
/// One lock guards every topic. Work under it is only bookkeeping and enqueueing to clients'
/// send queues, never socket I/O, so holding it while delivering is cheap and keeps each
/// publisher's messages in order at every subscriber.
/// </remarks>
internal sealed class TopicRouter
{
    private readonly object gate = new();
    private readonly Dictionary<string, Topic> topics = new(StringComparer.Ordinal);
    private readonly TypeRegistry types;

    // The topics whose type has a definition, read without the lock on each publish: a topic of
    // an unknown type costs one lookup more than before.
    private readonly ConcurrentDictionary<string, MessageConformer> conformers = new(StringComparer.Ordinal);

    public TopicRouter(TypeRegistry types)
    {
        this.types = types;
    }

    public void Advertise(BridgeConnection client, string topic, string type, string? id, bool latch)
    {
        // Looked up before the lock: the first use of a type parses its definitions.
        MessageConformer? conformer = Complete(client, ref type);
        lock (gate)
        {
            Topic state = Open(topic);
            try
            {
                RequireType(state, topic, type, "advertise", conformer);
                if (!state.Publishers.TryGetValue(client, out Dictionary<string, bool>? advertisements))
                {
                    advertisements = new Dictionary<string, bool>(StringComparer.Ordinal);
                    state.Publishers[client] = advertisements;
                }

                advertisements[id ?? ""] = latch;
            }
            finally
            {
                CloseIfUnused(topic, state);
            }
        }
    }

    public void Unadvertise(BridgeConnection client, string topic, string? id)
    {
        lock (gate)
        {
            if (!topics.TryGetValue(topic, out Topic? state) || !state.Publishers.TryGetValue(client, out Dictionary<string, bool>? advertisements))
            {
                throw new OperationRefusedException(StatusLevel.Warning, $"unadvertise: this client does not advertise {topic}.");
            }

            // As rosbridge_server: no id withdraws all of this client's advertisements of the
            // topic; an id withdraws only the advertisement made under it, and any other id
            // leaves the publisher in place (said here, where rosbridge says nothing).
            if (id is null)
            {
                advertisements.Clear();
            }
            else if (!advertisements.Remove(id))
            {
                throw new OperationRefusedException(StatusLevel.Warning, $"unadvertise: this client has no advertisement '{id}' of {topic}; it stays advertised.");
            }

            if (advertisements.Count == 0)
            {
                state.Publishers.Remove(client);
            }

            if (!advertisements.ContainsValue(true))
            {
                state.Latched.Remove(client);
            }

            CloseIfUnused(topic, state);
        }
    }

    /// <summary>
    /// Relays one <c>publish</c>: <paramref name="msg"/> is the message as parsed in the frame that
    /// brought it, checked and completed when its type is known, and written once, in UTF-8, into
    /// the one frame every subscriber gets (see <see cref="PublishFrame"/>).
    /// </summary>
    public void Publish(BridgeConnection client, string topic, JsonElement msg)
    {
        byte[] json;
        if (conformers.TryGetValue(topic, out MessageConformer? conformer))
        {
            try
            {
                json = conformer.ConformPublish(topic, msg);
            }
            catch (ConformanceException e)
            {
                throw new OperationRefusedException($"publish: {e.Message}; the message was not published on {topic}.");
            }
        }
        else
        {
            json = PublishFrame.Relay(topic, msg);
        }

        lock (gate)
        {
            if (!topics.TryGetValue(topic, out Topic? state))
            {
                return; // Nobody advertises or subscribes: nothing to deliver or latch.
            }

            var publish = new OutgoingPublish(topic, state.Type, json, conformer);
            if (state.Publishers.TryGetValue(client, out Dictionary<string, bool>? advertisements) && advertisements.ContainsValue(true))
            {
                state.Latched[client] = publish;
            }

            bool mayDrop = !MustNotBeDropped(state.Type);
            foreach (TopicSubscriber subscriber in state.Subscribers.Values)
            {
                subscriber.Deliver(publish, mayDrop);
            }
        }
    }

    // actionlib's goals, cancels and results travel as topics, but each one is an event that is
    // never repeated: a lagging client that lost one would wait forever (or mark the goal LOST).
    // Status arrays and feedback are superseded by the next ones, so they stay droppable.
    private static bool MustNotBeDropped(string? type) =>
        type is not null
        && (type.EndsWith("ActionResult", StringComparison.Ordinal)
            || type.EndsWith("ActionGoal", StringComparison.Ordinal)
            || RosTypeName.AreSame(type, "actionlib_msgs/GoalID"));

    public void Subscribe(BridgeConnection client, string topic, string? id, string? type, int throttleRate, int queueLength, TopicCompression compression = TopicCompression.None)
    {
        MessageConformer? conformer = type is null ? null : Complete(client, ref type);
        lock (gate)
        {
            Topic state = Open(topic);
            try
            {
                if (type is not null)
                {
                    RequireType(state, topic, type, "subscribe", conformer);
                }

                if (compression == TopicCompression.CborRaw)
                {
                    RequireSerializable(topic, state.Type);
                }

                bool first = !state.Subscribers.TryGetValue(client, out TopicSubscriber? subscriber);
                if (subscriber is null)
                {
                    subscriber = new TopicSubscriber(client);
                    state.Subscribers[client] = subscriber;
                }

                subscriber.Add(id, throttleRate, queueLength, compression);
                if (first)
                {
                    // A new subscriber hears each latching publisher's last message, as in ROS.
                    foreach (OutgoingPublish latched in state.Latched.Values)
                    {
                        subscriber.Deliver(latched);
                    }
                }
            }
            finally
            {
                CloseIfUnused(topic, state);
            }
        }
    }

    public void Unsubscribe(BridgeConnection client, string topic, string? id)
    {
        lock (gate)
        {
            if (!topics.TryGetValue(topic, out Topic? state) || !state.Subscribers.TryGetValue(client, out TopicSubscriber? subscriber))
            {
                throw new OperationRefusedException(StatusLevel.Warning, $"unsubscribe: this client has no subscription to {topic}.");
            }

            if (!subscriber.Remove(id))
            {
                throw new OperationRefusedException(StatusLevel.Warning, $"unsubscribe: this client has no subscription '{id}' to {topic}.");
            }

            if (subscriber.IsEmpty)
            {
                subscriber.Dispose();
                state.Subscribers.Remove(client);
                CloseIfUnused(topic, state);
            }
        }
    }

    /// <summary>The topics some client advertises or subscribes to now, for rosapi's view of the graph.</summary>
    public string[] TopicNames()
    {
        lock (gate)
        {
            return topics.Keys.ToArray();
        }
    }

    public void Disconnected(BridgeConnection client)
    {
        lock (gate)
        {
            foreach ((string name, Topic state) in topics.ToArray())
            {
                state.Publishers.Remove(client);
                state.Latched.Remove(client);
                if (state.Subscribers.Remove(client, out TopicSubscriber? subscriber))
                {
                    subscriber.Dispose();
                }

                CloseIfUnused(name, state);
            }
        }
    }

    /// <summary>Completes <paramref name="type"/> in the shape of <paramref name="client"/>'s dialect (see <see cref="RosTypeName"/>) and finds its definition under that name.</summary>
    private MessageConformer? Complete(BridgeConnection client, ref string type)
    {
        type = RosTypeName.Complete(client, type, RosTypeName.Kind.Message);
        MessageConformer? conformer = types.Message(type);
        if (conformer is not null && conformer.Shapes[0].Dialect == RosSharp.MessageGeneration.RosDialect.Ros2)
        {
            type = RosTypeName.Complete(client, type, RosTypeName.Kind.Message, onlyRos2Defines: true);
        }

        return conformer;
    }

    private void RequireType(Topic state, string topic, string type, string op, MessageConformer? conformer)
    {
        if (state.Type is { } established && !RosTypeName.AreSame(established, type))
        {
            throw new OperationRefusedException($"{op}: topic {topic} is already established with type {established}; refused {type}.");
        }

        if (state.Type is null)
        {
            state.Type = type;
            if (conformer is not null)
            {
                conformers[topic] = conformer;
            }
        }
    }

    // cbor-raw sends the ROS-serialized message, which the bridge can make only for types whose
    // layout it knows; anything else is refused up front rather than sent wrong.
    private static void RequireSerializable(string topic, string? type)
    {
        if (type is null)
        {
            throw new OperationRefusedException($"subscribe: cbor-raw on {topic} needs the topic's type; name it in 'type'.");
        }

        if (!Ros1Serializer.Knows(type))
        {
            throw new OperationRefusedException($"subscribe: cbor-raw is not available for {type} on {topic}: this bridge knows the serialized layout only of std_msgs/String, std_msgs/Bool, the numeric std_msgs types and std_msgs/Empty (ROS 1 names).");
        }
    }

    private Topic Open(string topic)
    {
        if (!topics.TryGetValue(topic, out Topic? state))
        {
            state = new Topic();
            topics[topic] = state;
        }

        return state;
    }

    // A topic nobody advertises or subscribes to is forgotten, type and latch included, as ROS forgets it.
    private void CloseIfUnused(string topic, Topic state)
    {
        if (state.Publishers.Count == 0 && state.Subscribers.Count == 0)
        {
            topics.Remove(topic);
            conformers.TryRemove(topic, out _);
        }
    }

    private sealed class Topic
    {
        public string? Type { get; set; }

        /// <summary>Each advertising client's advertisements of the topic: id → latch.</summary>
        public Dictionary<BridgeConnection, Dictionary<string, bool>> Publishers { get; } = new();

        /// <summary>The last message of each client that advertised the topic with <c>latch</c>.</summary>
        public Dictionary<BridgeConnection, OutgoingPublish> Latched { get; } = new();

        public Dictionary<BridgeConnection, TopicSubscriber> Subscribers { get; } = new();
    }
}
