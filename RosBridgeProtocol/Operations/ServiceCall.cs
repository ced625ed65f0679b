namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>call_service</c> operation: calls a service.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ServiceCall
{
    /// <summary>The operation's name on the wire, <c>call_service</c>.</summary>
    public string op => "call_service";

    /// <summary>Correlates the <c>service_response</c>.</summary>
    public string? id { get; set; }

    /// <summary>The service.</summary>
    public string service { get; set; } = "";

    /// <summary>The request.</summary>
    public object? args { get; set; }

    /// <summary>The largest response the bridge sends unfragmented.</summary>
    public int? fragment_size { get; set; }

    /// <summary>The response's compression.</summary>
    public string? compression { get; set; }

    /// <summary>Seconds the bridge waits for the service.</summary>
    public double? timeout { get; set; }
}
#pragma warning restore CA1707, IDE1006
