namespace RosSharp.RosBridgeClient;

using System;

/// <summary>A service call that the bridge or the service answered with <c>result: false</c>.</summary>
public sealed class RosServiceException : Exception
{
    /// <summary>Creates the exception for <paramref name="service"/> with the error text it returned.</summary>
    public RosServiceException(string service, string error)
        : base($"Service {service} failed: {error}")
    {
        Service = service;
        Error = error;
    }

    /// <summary>The service's name.</summary>
    public string Service { get; }

    /// <summary>The error text in the response.</summary>
    public string Error { get; }
}
