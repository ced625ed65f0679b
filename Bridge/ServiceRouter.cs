namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Services offered by clients (<c>advertise_service</c>) and the calls other clients make to
/// them. The bridge calls the provider under its own id, <c>service_request:&lt;service&gt;:&lt;n&gt;</c>,
/// and answers the caller under the caller's id, so callers' ids never meet.
/// </summary>
/// <remarks>
/// Better than rosbridge's Python server: a call pending at a provider that unadvertises or
/// disconnects is answered at once with <c>result: false</c> and the reason, instead of hanging.
/// </remarks>
internal sealed class ServiceRouter
{
    private readonly object gate = new();
    private readonly OfferRegistry providers = new("service");
    private readonly Dictionary<string, PendingCall> pending = new(StringComparer.Ordinal);
    private long nextCall;

    public void Advertise(BridgeConnection client, string service, string type)
    {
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

            string callId = $"service_request:{service}:{++nextCall}";
            pending[callId] = new PendingCall(client, id, service, provider.Client);
            provider.Client.Send(new ServiceCall { id = callId, service = service, args = args });
        }
    }

    public void Respond(BridgeConnection client, string service, string? id, RawJson? values, bool result)
    {
        lock (gate)
        {
            // Only the provider that was called may answer: ids are scoped to their connection.
            if (id is null || !pending.TryGetValue(id, out PendingCall? call) || call.Provider != client)
            {
                throw new OperationRefusedException(StatusLevel.Warning, $"service_response: no call '{id}' of service {service} is waiting for this client's answer.");
            }

            pending.Remove(id);
            call.Caller.Send(new ServiceResponse { id = call.CallerId, service = call.Service, values = values, result = result });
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

    private sealed record PendingCall(BridgeConnection Caller, string? CallerId, string Service, BridgeConnection Provider);
}
