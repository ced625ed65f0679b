namespace RosSharp.RosBridgeClient;

using System;

/// <summary>A wait on the bridge (a service response, a goal's result) ran out of time.</summary>
public sealed class RosTimeoutException : TimeoutException
{
    /// <summary>Creates the exception with a message that names what was awaited and for how long.</summary>
    public RosTimeoutException(string message)
        : base(message)
    {
    }
}
