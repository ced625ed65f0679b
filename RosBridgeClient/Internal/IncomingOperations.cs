namespace RosSharp.RosBridgeClient.Internal;

using System;
using System.Buffers;
using System.Linq;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeProtocol.Compression;
using RosSharp.RosBridgeProtocol.Fragments;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.RosBridgeClient.Serializers.Cbor;

/// <summary>
/// What a socket does with each frame it receives: reads CBOR frames as envelopes of their own
/// (<see cref="CborIncomingMessage"/>), unpacks <c>png</c> messages and <c>fragment</c> series to
/// the JSON text they stand for, then routes the message by its op to the registry it is for. Runs on the receive loop:
/// nothing here may run user code or block, so each handler's work is only ever queued.
/// </summary>
internal sealed class IncomingOperations
{
    private readonly ISerializer serializer;
    private readonly LogSink log;
    private readonly Uri uri;
    private readonly long maxMessageSize;
    private readonly FragmentAssembler fragments;
    private readonly TopicRegistry topics;
    private readonly Registry<PendingCall> pendingCalls;
    private readonly Registry<ServiceProvider> services;
    private readonly Registry<SentGoal> sentGoals;
    private readonly Registry<ActionProvider> actions;
    private readonly Action<RosStatusMessage> statusReceived;

    /// <param name="options">Bounds the messages and fragment series taken in.</param>
    /// <param name="serializer">Parses each message.</param>
    /// <param name="log">Where skipped and dropped messages are told of.</param>
    /// <param name="uri">The server's address, for the log.</param>
    /// <param name="topics">Where <c>publish</c> goes.</param>
    /// <param name="pendingCalls">Where <c>service_response</c> goes.</param>
    /// <param name="services">Where <c>call_service</c> goes.</param>
    /// <param name="sentGoals">Where <c>action_feedback</c> and <c>action_result</c> go.</param>
    /// <param name="actions">Where <c>send_action_goal</c> and <c>cancel_action_goal</c> go.</param>
    /// <param name="statusReceived">Takes each <c>status</c>, once logged; it must only queue.</param>
    public IncomingOperations(
        RosSocketOptions options,
        ISerializer serializer,
        LogSink log,
        Uri uri,
        TopicRegistry topics,
        Registry<PendingCall> pendingCalls,
        Registry<ServiceProvider> services,
        Registry<SentGoal> sentGoals,
        Registry<ActionProvider> actions,
        Action<RosStatusMessage> statusReceived)
    {
        this.serializer = serializer;
        this.log = log;
        this.uri = uri;
        maxMessageSize = options.MaxMessageSize;
        fragments = new FragmentAssembler(options.MaxMessageSize, options.FragmentTimeout, dropped: text => log.WarnRepeated("Dropped a fragmented message", text));
        this.topics = topics;
        this.pendingCalls = pendingCalls;
        this.services = services;
        this.sentGoals = sentGoals;
        this.actions = actions;
        this.statusReceived = statusReceived;
    }

    /// <summary>
    /// Handles one frame as the transport received it. <see cref="Protocols.IProtocol"/> hands over
    /// bytes without the frame's kind, and a transport written for it must keep working, so the kind
    /// is told from the first byte instead: rosbridge's text is a JSON object (<c>{</c>, or
    /// whitespace before it), its binary frames a CBOR map (0xA0–0xBF), which JSON never starts with.
    /// </summary>
    public void ReceiveFrame(byte[] frame)
    {
        if (frame.LongLength > maxMessageSize)
        {
            // The built-in transports refuse these themselves; this bounds a user's IProtocol,
            // after it has read the message, before any parsing.
            log.WarnRepeated("Skipped an oversized message", OversizedMessage.Describe(uri, frame.LongLength, maxMessageSize));
            return;
        }

        if (!CborToJson.IsCborMap(frame))
        {
            Receive(frame);
            return;
        }

        IncomingMessage message;
        try
        {
            message = ReadCbor(frame);
        }
        catch (FormatException e)
        {
            log.WarnRepeated("Skipped an unreadable binary message", $"Skipped a binary message from the bridge: {e.Message}");
            return;
        }
        catch (RosSerializationException e)
        {
            log.WarnRepeated("Skipped an unreadable message", $"Skipped a message from the bridge: {e.Message}");
            return;
        }

        Route(message);
    }

    /// <summary>
    /// A binary frame as an envelope. With the built-in serializers, read directly, its payloads
    /// decoded straight into their types (no JSON, no base64 of a byte string); a user's own
    /// serializer gets the frame's JSON form, as it always has.
    /// </summary>
    private IncomingMessage ReadCbor(byte[] frame) => serializer switch
    {
        MicrosoftSerializer => CborIncomingMessage.Read(frame, serializer, ignoreCase: false),
        NewtonsoftSerializer => CborIncomingMessage.Read(frame, serializer, ignoreCase: true),
        _ => serializer.Parse(CborToJson.Convert(frame)),
    };

    /// <summary>
    /// Parses and routes one message, then gives back the parser's hold on it: whatever reads it
    /// later, off this loop, took a hold of its own while it was routed. Only a message the
    /// built-in serializer parsed is known to be this loop's alone; a user's serializer (one that
    /// wraps the built-in, say) may keep what it returns.
    /// </summary>
    private void Receive(ReadOnlyMemory<byte> utf8) => Receive(utf8, rented: null);

    /// <summary>
    /// As <see cref="Receive(ReadOnlyMemory{byte})"/>, over bytes in <paramref name="rented"/>, an
    /// array of the shared pool that goes back there once nothing reads from it: with the built-in
    /// System.Text.Json serializer, with the document parsed over it. Newtonsoft's keeps the
    /// payloads as ranges of the bytes it parsed, read later on the consumers' queues, and a user's
    /// serializer may keep what it is given, so each of those gets an array of its own.
    /// </summary>
    private void Receive(ReadOnlyMemory<byte> utf8, byte[]? rented)
    {
        IncomingMessage message;
        try
        {
            message = (serializer, rented) switch
            {
                (_, null) => serializer.Parse(utf8),
                (MicrosoftSerializer, _) => MicrosoftSerializer.Parse(utf8, rented),
                _ => serializer.Parse(utf8.ToArray()),
            };
        }
        catch (RosSerializationException e)
        {
            log.WarnRepeated("Skipped an unreadable message", $"Skipped a message from the bridge: {e.Message}");
            return;
        }
        finally
        {
            if (rented is not null && serializer is not MicrosoftSerializer)
            {
                ArrayPool<byte>.Shared.Return(rented);
            }
        }

        try
        {
            Route(message);
        }
        finally
        {
            if (serializer is MicrosoftSerializer)
            {
                message.Release();
            }
        }
    }

    /// <summary>Routes one parsed message by its op.</summary>
    private void Route(IncomingMessage message)
    {
        string? op = message.Op;
        switch (op)
        {
            case "publish":
                OnPublish(message);
                break;
            case "service_response":
                OnServiceResponse(message);
                break;
            case "call_service":
                OnCallService(message);
                break;
            case "send_action_goal":
                OnActionGoal(message);
                break;
            case "cancel_action_goal":
                OnActionCancel(message);
                break;
            case "action_feedback":
                OnActionFeedback(message);
                break;
            case "action_result":
                OnActionResult(message);
                break;
            case "fragment":
                OnFragment(message);
                break;
            case "png":
                OnPng(message);
                break;
            case "status":
                OnStatus(message);
                break;
            case null:
                log.WarnRepeated("Skipped a message without an op", "Skipped a message from the bridge without an 'op' field.");
                break;
            default:
                log.WarnRepeated("Skipped a message with an unknown op", $"Skipped a message from the bridge with the unknown op '{op}'.");
                break;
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

        if (!topics.TryGetSubscribers(topic, out TopicSubscriber[]? subscribers))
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

    private void OnServiceResponse(IncomingMessage message)
    {
        string? id = message.Id;
        if (!pendingCalls.TryRemove(id, out PendingCall? call))
        {
            log.Debug($"Skipped a service_response for the unknown call '{id}'.");
            return;
        }

        // The caller reads the response on its own thread and gives the hold back.
        message.Retain();
        if (!call.Response.TrySetResult(message))
        {
            message.Release();
        }
    }

    private void OnCallService(IncomingMessage message)
    {
        string? service = message.GetString("service");
        if (!services.TryGet(service, out ServiceProvider? provider))
        {
            log.WarnRepeated("Skipped a call_service for a service not offered", $"Skipped a call_service for '{service}', which this socket does not offer.");
            return;
        }

        provider.Call(message.Id, message.GetPayload("args"));
    }

    private void OnActionGoal(IncomingMessage message)
    {
        string? action = message.GetString("action");
        if (!actions.TryGet(action, out ActionProvider? provider))
        {
            log.WarnRepeated("Skipped a goal for an action not offered", $"Skipped a goal for '{action}', which this socket does not offer.");
            return;
        }

        provider.Goal(message);
    }

    private void OnActionCancel(IncomingMessage message)
    {
        string? action = message.GetString("action");
        string? id = message.Id;
        if (id is null || !actions.TryGet(action, out ActionProvider? provider))
        {
            log.WarnRepeated("Skipped a cancel for an action not offered", $"Skipped a cancel for '{action}', which this socket does not offer.");
            return;
        }

        provider.Cancel(id);
    }

    private void OnActionFeedback(IncomingMessage message)
    {
        string? id = message.Id;
        MessagePayload? values = message.GetPayload("values");
        if (values is null || !sentGoals.TryGet(id, out SentGoal? goal))
        {
            log.Debug($"Skipped action_feedback for the unknown goal '{id}'.");
            return;
        }

        goal.Feedback(values);
    }

    private void OnActionResult(IncomingMessage message)
    {
        string? id = message.Id;
        if (!sentGoals.TryRemove(id, out SentGoal? goal))
        {
            log.Debug($"Skipped action_result for the unknown goal '{id}'.");
            return;
        }

        goal.Result(message);
    }

    private void OnFragment(IncomingMessage message)
    {
        if (FragmentFields.Read(message, out string? problem, out string? field) is not { } fragment)
        {
            log.WarnRepeated($"Skipped a fragment with an unusable {field}", $"Skipped a fragment: {problem}.");
            return;
        }

        (byte[] Rented, int Length)? whole;
        try
        {
            whole = fragments.Add(fragment.Id, fragment.Num, fragment.Total, fragment.Data);
        }
        catch (FormatException e)
        {
            log.WarnRepeated("Dropped a fragmented message", $"Dropped a fragmented message: {e.Message}.");
            return;
        }

        if (whole is { } joined)
        {
            Receive(joined.Rented.AsMemory(0, joined.Length), joined.Rented);
        }
    }

    private void OnStatus(IncomingMessage message)
    {
        string level = message.GetString("level") ?? "none";
        string text = message.GetString("msg") ?? "";
        var status = new RosStatusMessage(level, text, message.Id);
        string line = $"rosbridge {level}: {text}" + (status.Id is null ? "" : $" (id {status.Id})");

        // A bridge can repeat a status without bound (the same error for each message of a
        // flood): the log gets the first of each level and a count, the event every one.
        LogLevel logLevel = level switch
        {
            "error" => LogLevel.Error,
            "warning" => LogLevel.Warning,
            _ => LogLevel.Information,
        };
        log.WriteRepeated(logLevel, $"rosbridge {(logLevel == LogLevel.Information ? "info" : level)}", line);

        statusReceived(status);
    }

    /// <summary>An op <c>png</c>: a whole message packed into the pixels of a PNG (rosbridge's <c>compression: "png"</c>).</summary>
    private void OnPng(IncomingMessage message)
    {
        string? data = message.GetString("data");
        if (data is null)
        {
            log.WarnRepeated("Skipped a png message without data", "Skipped a png message without a string 'data'.");
            return;
        }

        byte[] json;
        try
        {
            json = PngText.Decode(data, maxMessageSize);
        }
        catch (FormatException e)
        {
            log.WarnRepeated("Skipped an unreadable png message", $"Skipped a png message: {e.Message}");
            return;
        }

        Receive(json);
    }
}
