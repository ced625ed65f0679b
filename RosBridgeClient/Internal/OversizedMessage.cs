namespace RosSharp.RosBridgeClient.Internal;

using System;

/// <summary>The one wording of "a received message was over the limit", wherever it is refused.</summary>
internal static class OversizedMessage
{
    public static string Describe(Uri uri, long length, long maxBytes) =>
        $"Skipped a message of {length} bytes from {uri}: it is larger than MaxMessageSize ({maxBytes}).";
}
