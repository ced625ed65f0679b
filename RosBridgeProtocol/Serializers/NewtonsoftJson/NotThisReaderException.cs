namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;

/// <summary>
/// What <see cref="Utf8PayloadReader"/> cannot read as Newtonsoft would; the caller reads the
/// value again with Newtonsoft's own reader. Never surfaces outside the serializer.
/// </summary>
internal sealed class NotThisReaderException : Exception
{
    public NotThisReaderException(Exception inner)
        : base("System.Text.Json does not read this value as Newtonsoft does.", inner)
    {
    }
}
