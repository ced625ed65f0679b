namespace RosSharp.RosBridgeClient.Operations;

/// <summary>The <c>service_response</c> operation: answers a service call.</summary>
#pragma warning disable CA1707, IDE1006 // Field names are the protocol's own.
public sealed class ServiceResponse
{
    /// <summary>The operation's name on the wire, <c>service_response</c>.</summary>
    public string op => "service_response";

    /// <summary>The id of the call being answered.</summary>
    public string? id { get; set; }

    /// <summary>The service.</summary>
    public string service { get; set; } = "";

    /// <summary>
    /// The response object. From a provider it must be an object, also with <see cref="result"/>
    /// false (rosbridge drops anything else); from a bridge, an error text when the call failed.
    /// </summary>
    public object? values { get; set; }

    /// <summary>Whether the call succeeded.</summary>
    public bool result { get; set; }
}
#pragma warning restore CA1707, IDE1006
