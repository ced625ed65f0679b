namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;

/// <summary>The CBOR does not fit the type the way the direct decoder reads it: take the JSON route.</summary>
internal sealed class CborMismatchException : Exception
{
    public CborMismatchException(string message)
        : base(message)
    {
    }
}
