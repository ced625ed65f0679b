namespace RosSharp.Bridge;

using System;
using System.Net.WebSockets;
using System.Text;
using Microsoft.Extensions.Logging;
using RosSharp.Bridge.Rosapi;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Parses each message a client sends, checks its fields and routes it to the topic, service or
/// action router. Anything it cannot carry out is answered with a <c>status</c> message to that
/// client alone; the connection stays usable.
/// </summary>
internal sealed class OperationDispatcher
{
    // The ops Route carries out; a message with any other op is refused before its fields count.
    private static readonly System.Collections.Generic.HashSet<string> KnownOps = new(StringComparer.Ordinal)
    {
        "advertise", "unadvertise", "publish", "subscribe", "unsubscribe", "call_service", "advertise_service",
        "unadvertise_service", "service_response", "advertise_action", "unadvertise_action", "send_action_goal",
        "cancel_action_goal", "action_feedback", "action_result", "fragment", "set_level", "auth",
    };

    private readonly ISerializer serializer;
    private readonly TopicRouter topics;
    private readonly ServiceRouter services;
    private readonly ActionRouter actions;
    private readonly ActionServersService? rosapi;
    private readonly AuthenticationCheck? authentication;
    private readonly ILogger logger;

    public OperationDispatcher(ISerializer serializer, TopicRouter topics, ServiceRouter services, ActionRouter actions, ActionServersService? rosapi, AuthenticationCheck? authentication, ILogger logger)
    {
        this.rosapi = rosapi;
        this.authentication = authentication;
        this.serializer = serializer;
        this.topics = topics;
        this.services = services;
        this.actions = actions;
        this.logger = logger;
    }

    /// <summary>Handles one whole message. Runs on the client's read loop: it never waits on another client.</summary>
    public void Dispatch(BridgeConnection client, ReadOnlyMemory<byte> utf8Json)
    {
        IncomingMessage message;
        try
        {
            message = serializer.Parse(utf8Json);
        }
        catch (RosSerializationException e)
        {
            if (MustAuthenticate(client))
            {
                Unauthenticated(client, "authentication required: the first message must be 'auth'", null);
                return;
            }

            Refuse(client, "Refused an unreadable message", StatusLevel.Error, e.Message, null);
            return;
        }

        try
        {
            using (Types.NonFiniteFrame.Enter(IncomingMessages.HadNonFiniteLiterals(message)))
            {
                Dispatch(client, message);
            }
        }
        finally
        {
            // Every operation is carried out by now, and nothing keeps an element of its frame (it
            // is over the read loop's buffer): the document's pooled metadata can go back.
            IncomingMessages.Release(message);
        }
    }

    private void Dispatch(BridgeConnection client, IncomingMessage message)
    {
        string? id = message.Id;
        string op = message.Op ?? "";
        if (MustAuthenticate(client))
        {
            Authenticate(client, message, op, id);
            return;
        }

        try
        {
            if (message.KindOf("op") != FieldKind.String)
            {
                throw new OperationRefusedException(message.KindOf("op") == FieldKind.Missing
                    ? "The message has no 'op' field; every rosbridge operation names its op."
                    : "The message's 'op' field is not a string.");
            }

            var fields = new OperationReader(message, op);
            fields.OptionalString("id");
            if (KnownOps.Contains(op))
            {
                ApplyFragmentSize(client, message, fields);
            }

            Route(client, op, id, fields);
        }
        catch (OperationRefusedException e)
        {
            Refuse(client, KnownOps.Contains(op) ? $"Refused a '{op}'" : "Refused an unknown op", e.Level, e.Message, id);
        }
#pragma warning disable CA1031 // A bug in one operation must not end the connection; the client hears of it.
        catch (Exception e)
#pragma warning restore CA1031
        {
            logger.LogError(e, "Client {Number}: the bridge failed to carry out '{Op}'.", client.Number, op);
            client.SendStatus(StatusLevel.Error, $"{op}: the bridge failed: {e.Message}", id);
        }
    }

    /// <summary>Called when the client sent a message over the size limit, which the read loop refused unread.</summary>
    public void Oversized(BridgeConnection client)
    {
        if (MustAuthenticate(client))
        {
            Unauthenticated(client, "authentication required: the first message must be 'auth'", null);
        }
    }

    /// <summary>Ends everything the client took part in; called once, when it has gone.</summary>
    public void Disconnected(BridgeConnection client)
    {
        topics.Disconnected(client);
        services.Disconnected(client);
        actions.Disconnected(client);
    }

    private static void RequireNoCompression(OperationReader fields)
    {
        string? compression = fields.OptionalString("compression");
        if (compression is not null and not "none")
        {
            throw new OperationRefusedException($"{fields.Op}: compression '{compression}' is not supported by this bridge; use 'none'.");
        }
    }

    /// <summary>
    /// rosbridge's protocol.py takes a <c>fragment_size</c> from any message of a known op, before
    /// the op runs, as the connection's fragment size from then on (a <c>null</c> one turns
    /// fragmenting off). It takes any value; one that is not a positive integer breaks every later
    /// send to that client there, so here it is refused instead and changes nothing.
    /// </summary>
    private static void ApplyFragmentSize(BridgeConnection client, IncomingMessage message, OperationReader fields)
    {
        switch (message.KindOf("fragment_size"))
        {
            case FieldKind.Missing:
                return;
            case FieldKind.Null:
                client.FragmentSize = null;
                return;
            default:
                client.FragmentSize = (int)fields.RequireInteger("fragment_size", 1, int.MaxValue);
                return;
        }
    }

    private void Route(BridgeConnection client, string op, string? id, OperationReader fields)
    {
        switch (op)
        {
            case "advertise":
                fields.OptionalInteger("queue_size", 0, int.MaxValue);
                topics.Advertise(client, fields.RequireString("topic"), fields.RequireString("type"), id, fields.OptionalBoolean("latch") ?? false);
                break;
            case "unadvertise":
                topics.Unadvertise(client, fields.RequireString("topic"), id);
                break;
            case "publish":
                topics.Publish(client, fields.RequireString("topic"), fields.RequireElement("msg"));
                break;
            case "subscribe":
                topics.Subscribe(
                    client,
                    fields.RequireString("topic"),
                    id,
                    fields.OptionalString("type"),
                    (int)(fields.OptionalInteger("throttle_rate", 0, int.MaxValue) ?? 0),
                    (int)(fields.OptionalInteger("queue_length", 0, int.MaxValue) ?? 0),
                    Compression.TopicCompressions.Parse(fields.OptionalString("compression")));
                break;
            case "unsubscribe":
                topics.Unsubscribe(client, fields.RequireString("topic"), id);
                break;
            case "call_service":
                fields.OptionalNumber("timeout");
                RequireNoCompression(fields);
                string service = fields.RequireString("service");
                RawJson args = fields.Arguments("args");
                // A ROS graph offers each action's cancel service, and rosapi its own services; a
                // client's own service of that name comes first.
                if (services.Offers(service))
                {
                    services.Call(client, service, id, args);
                }
                else if (rosapi is not null && ActionServersService.IsCalled(service))
                {
                    rosapi.Call(client, service, id);
                }
                else if (!actions.CancelGoals(client, service, id, args))
                {
                    services.Call(client, service, id, args);
                }

                break;
            case "advertise_service":
                services.Advertise(client, fields.RequireString("service"), fields.RequireString("type"));
                break;
            case "unadvertise_service":
                services.Unadvertise(client, fields.RequireString("service"));
                break;
            case "service_response":
                string answered = fields.RequireString("service");
                // Required, as rosbridge requires it, and then ignored, as rosbridge ignores it.
                fields.RequireBoolean("result");
                services.Respond(client, answered, id, fields.AnswerValues("values", out string? responseRefusal), responseRefusal);
                break;
            case "advertise_action":
                actions.Advertise(client, fields.RequireString("action"), fields.RequireString("type"));
                break;
            case "unadvertise_action":
                actions.Unadvertise(client, fields.RequireString("action"));
                break;
            case "send_action_goal":
                RequireNoCompression(fields);
                actions.SendGoal(
                    client,
                    fields.RequireString("action"),
                    fields.RequireString("action_type"),
                    id,
                    fields.Arguments("args"),
                    fields.OptionalBoolean("feedback") ?? false);
                break;
            case "cancel_action_goal":
                actions.Cancel(client, fields.RequireString("action"), fields.RequireString("id"));
                break;
            case "action_feedback":
                actions.Feedback(client, fields.RequireString("action"), fields.RequireString("id"), fields.RequireElement("values"));
                break;
            case "action_result":
                string ended = fields.RequireString("action");
                string goalId = fields.RequireString("id");
                int status = (int)fields.RequireInteger("status", 0, 6);
                bool delivered = fields.RequireBoolean("result");
                actions.Result(client, ended, goalId, fields.AnswerValues("values", out string? resultRefusal), resultRefusal, status, delivered);
                break;
            case "fragment":
                Reassemble(client, fields);
                break;
            case "set_level":
                string level = fields.RequireString("level");
                client.StatusLevel = StatusLevel.Parse(level)
                    ?? throw new OperationRefusedException($"set_level: the level '{level}' is unknown; it must be info, warning, error or none.");
                break;
            case "auth":
                // Without a secret every client is let in; with one, a client's first auth was checked already.
                logger.LogDebug("Client {Number} sent auth; nothing to check.", client.Number);
                break;
            default:
                throw new OperationRefusedException($"The op '{op}' is unknown to this bridge.");
        }
    }

    private bool MustAuthenticate(BridgeConnection client) => authentication is not null && !client.IsAuthenticated;

    private void Authenticate(BridgeConnection client, IncomingMessage message, string op, string? id)
    {
        string? refusal;
        if (op != "auth")
        {
            string shown = op.Length > 24 ? op[..24] + "…" : op;
            refusal = $"authentication required: the first message must be 'auth', not '{shown}'";
        }
        else
        {
            try
            {
                refusal = authentication!.Refusal(new OperationReader(message, op), message);
            }
            catch (OperationRefusedException e)
            {
                refusal = e.Message;
            }
        }

        if (refusal is null)
        {
            if (!client.MarkAuthenticated())
            {
                // Too late or no room: it is being closed, and said why.
                return;
            }

            logger.LogInformation("Client {Number} ({Remote}) authenticated.", client.Number, client.Remote);
            return;
        }

        Unauthenticated(client, refusal, id);
    }

    private void Unauthenticated(BridgeConnection client, string refusal, string? id)
    {
        logger.LogWarning("Client {Number} ({Remote}) refused: {Reason}; disconnecting it.", client.Number, client.Remote, refusal);
        client.SendStatus(StatusLevel.Error, refusal, id);

        // A close reason may hold at most 123 bytes.
        string reason = Encoding.UTF8.GetByteCount(refusal) <= 123 ? refusal : "authentication failed";
        client.Close(WebSocketCloseStatus.PolicyViolation, reason);
    }

    private void Reassemble(BridgeConnection client, OperationReader fields)
    {
        string id = fields.RequireString("id");
        byte[] data = Encoding.UTF8.GetBytes(fields.RequireString("data"));
        long num = fields.RequireInteger("num", 0, long.MaxValue);
        long total = fields.RequireInteger("total", 1, long.MaxValue);
        (byte[] Rented, int Length)? whole;
        try
        {
            whole = client.Fragments.Add(id, num, total, data);
        }
        catch (FormatException e)
        {
            throw new OperationRefusedException($"fragment: {e.Message}; the series was dropped.");
        }

        if (whole is { } joined)
        {
            try
            {
                Dispatch(client, joined.Rented.AsMemory(0, joined.Length));
            }
            finally
            {
                // Dispatch keeps nothing of the frame it handled.
                System.Buffers.ArrayPool<byte>.Shared.Return(joined.Rented);
            }
        }
    }

    private void Refuse(BridgeConnection client, string kind, StatusLevel level, string text, string? id)
    {
        if (level == StatusLevel.Error)
        {
            if (client.AdmitWarning(kind))
            {
                logger.LogWarning("Client {Number}: {Text}", client.Number, text);
            }
        }
        else
        {
            logger.LogDebug("Client {Number}: {Text}", client.Number, text);
        }

        client.SendStatus(level, text, id);
    }
}
