namespace RosSharp.RosBridgeClient.Serializers;

using System;

/// <summary>JSON that cannot be read, or read into the type asked for.</summary>
public sealed class RosSerializationException : Exception
{
    /// <summary>Creates the exception with a message and the serializer's own error.</summary>
    public RosSerializationException(string message, Exception? innerException = null)
        : base(message, innerException)
    {
    }
}
