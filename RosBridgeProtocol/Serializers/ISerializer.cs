namespace RosSharp.RosBridgeClient.Serializers;

using System;

/// <summary>
/// Turns rosbridge envelopes and ROS messages into UTF-8 JSON and back. Implementations must be
/// thread-safe: one instance serves every thread of a <c>RosSocket</c>.
/// </summary>
/// <remarks>
/// Both built-in serializers (<see cref="MicrosoftSerializer"/>, <see cref="NewtonsoftSerializer"/>)
/// write the same bytes for the same object: fields in declaration order, <c>null</c> fields
/// omitted, <c>uint8[]</c> as base64, non-finite floating-point numbers as <c>NaN</c>, <c>Infinity</c> and <c>-Infinity</c> (as Python's json, and so rosbridge, reads them; <c>null</c> with the <c>nonFiniteAsNull</c> constructor), and
/// non-ASCII text unescaped.
/// </remarks>
public interface ISerializer
{
    /// <summary>A short name for logs and command lines (<c>microsoft</c>, <c>newtonsoft</c>).</summary>
    string Name { get; }

    /// <summary>Serializes <paramref name="value"/> to UTF-8 JSON.</summary>
    byte[] Serialize<T>(T value);

    /// <summary>Parses one received envelope.</summary>
    /// <exception cref="RosSerializationException">The text is not a JSON object.</exception>
    IncomingMessage Parse(ReadOnlyMemory<byte> utf8Json);

    /// <summary>Deserializes UTF-8 JSON to <typeparamref name="T"/>.</summary>
    /// <exception cref="RosSerializationException">The JSON does not fit <typeparamref name="T"/>.</exception>
    T Deserialize<T>(ReadOnlyMemory<byte> utf8Json);
}
