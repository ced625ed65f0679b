namespace RosSharp.RosBridgeClient.Internal;

using System;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>A service a socket offers: <see cref="Call"/> queues one incoming call (its id and args) for the handler.</summary>
internal sealed class ServiceProvider
{
    public ServiceProvider(string type, Action<string?, MessagePayload?> call)
    {
        Type = type;
        Call = call;
    }

    public string Type { get; }

    public Action<string?, MessagePayload?> Call { get; }
}
