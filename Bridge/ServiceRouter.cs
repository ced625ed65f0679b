namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Services offered by clients (<c>advertise_service</c>) and the calls other clients make to
/// them. The bridge calls the provider under its own id, <c>service_request:&lt;service&gt;:&lt;n&gt;</c>,
/// and answers the caller under the caller's id, so callers' ids never meet. For a service type the
/// bridge has a definition for, the request and the response are checked and completed as rosbridge
/// fills them (<see cref="TypeRegistry"/>).
/// </summary>
/// <remarks>
/// Better than rosbridge's Python server: a call pending at a provider that unadvertises or
/// disconnects, a call to a service nobody offers, and a call whose provider's answer rosbridge
/// would drop (see <see cref="Respond"/>) are answered at once with <c>result: false</c> and the
/// reason, instead of hanging.
/// </remarks>
internal sealed class ServiceRouter
{
    private readonly object gate = new();
    private readonly OfferRegistry providers = new("service");
    private readonly Dictionary<string, PendingCall> pending = new(StringComparer.Ordinal);
    private readonly TypeRegistry types;
    private long nextCall;

    public ServiceRouter(TypeRegistry types)
    {
        this.types = types;
    }

    public void Advertise(BridgeConnection client, string service, string type)
    {
        // Parsed now, outside the lock, so no call waits on the first parse of the type's definitions.
        type = RosTypeName.Complete(client, type, RosTypeName.Kind.Service);
        if (types.Service(type) is { } known && known.Request.Shapes[0].Dialect == RosSharp.MessageGeneration.RosDialect.Ros2)
        {
            type = RosTypeName.Complete(client, type, RosTypeName.Kind.Service, onlyRos2Defines: true);
        }

        lock (gate)
        {
            providers.Add("advertise_service", client, service, type);
        }
    }

    public void Unadvertise(BridgeConnection client, string service)
    {
        lock (gate)
        {
            providers.Remove("unadvertise_service", client, service);
            FailCalls(call => call.Provider == client && call.Service == service, name => $"service {name} was withdrawn before it answered");
        }
    }

    /// <summary>Whether a client offers <paramref name="service"/>.</summary>
    public bool Offers(string service)
    {
        lock (gate)
        {
            return providers.TryGet(service, out _);
        }
    }

    public void Call(BridgeConnection client, string service, string? id, RawJson args)
    {
        lock (gate)
        {
            if (!providers.TryGet(service, out OfferRegistry.Offer? provider))
            {
                client.Send(new ServiceResponse { id = id, service = service, values = $"no client offers service {service}", result = false });
                return;
            }

            if (types.Service(provider.Type) is { } known)
            {
                try
                {
                    args = known.Request.ConformArguments(args);
                }
                catch (ConformanceException e)
                {
                    // As rosbridge: the caller's call fails with the reason, and it hears a status error too.
                    string reason = $"call_service: {e.Message}; the call was not passed on to the service.";
                    client.Send(new ServiceResponse { id = id, service = service, values = reason, result = false });
                    throw new OperationRefusedException(reason);
                }
            }

            string callId = $"service_request:{service}:{++nextCall}";
            pending[callId] = new PendingCall(client, id, service, provider.Client, provider.Type);
            provider.Client.Send(new ServiceCall { id = callId, service = service, args = args });
        }
    }

    /// <summary>
    /// A provider's <c>service_response</c>, passed on as rosbridge delivers it: both branches
    /// (<c>service_response.py</c>) ignore <c>result</c> and hand the caller the provider's
    /// <c>values</c> as the response, so the caller gets <c>result: true</c> either way. An answer
    /// rosbridge drops for its types — <c>values</c> missing or not an object — leaves its caller
    /// waiting for ever; here the call fails for the caller with rosbridge's error shape
    /// (<c>result: false</c>, the reason in <c>values</c>), and the provider gets a <c>status</c>
    /// error naming the field.
    /// </summary>
    public void Respond(BridgeConnection client, string service, string? id, RawJson? values, string? valuesRefusal)
    {
        lock (gate)
        {
            // Only the provider that was called may answer: ids are scoped to their connection.
            if (id is null || !pending.TryGetValue(id, out PendingCall? call) || call.Provider != client)
            {
                throw new OperationRefusedException(StatusLevel.Warning, $"service_response: no call '{id}' of service {service} is waiting for this client's answer.");
            }

            pending.Remove(id);
            string? refusal = valuesRefusal
                ?? (values is null ? "service_response: the field 'values' is missing; it must be the response object, with result true or false." : null);
            if (refusal is null && types.Service(call.Type) is { } known)
            {
                try
                {
                    values = known.Response.Conform(values!);
                }
                catch (ConformanceException e)
                {
                    refusal = $"service_response: {e.Message}.";
                }
            }
            if (refusal is not null)
            {
                call.Caller.Send(new ServiceResponse { id = call.CallerId, service = call.Service, values = $"service {call.Service} gave an answer rosbridge drops: {refusal}", result = false });
                throw new OperationRefusedException(
                    $"{refusal} rosbridge drops such an answer and its caller waits for ever; this bridge failed call '{id}' for its caller.");
            }

            // A provider's result:false reaches a ROS caller through rosbridge as a response of
            // defaults (rosbridge fills them in; this bridge relays the values as sent).
            call.Caller.Send(new ServiceResponse { id = call.CallerId, service = call.Service, values = values, result = true });
        }
    }

    public void Disconnected(BridgeConnection client)
    {
        lock (gate)
        {
            providers.RemoveAll(client);
            FailCalls(call => call.Provider == client, name => $"the client offering service {name} disconnected before it answered");

            // Calls this client made can no longer be answered; a late response is ignored.
            foreach (string callId in pending.Where(p => p.Value.Caller == client).Select(p => p.Key).ToArray())
            {
                pending.Remove(callId);
            }
        }
    }

    private void FailCalls(Func<PendingCall, bool> affected, Func<string, string> reason)
    {
        foreach ((string callId, PendingCall call) in pending.Where(p => affected(p.Value)).ToArray())
        {
            pending.Remove(callId);
            call.Caller.Send(new ServiceResponse { id = call.CallerId, service = call.Service, values = reason(call.Service), result = false });
        }
    }

    private sealed record PendingCall(BridgeConnection Caller, string? CallerId, string Service, BridgeConnection Provider, string Type);
}
