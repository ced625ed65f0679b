namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using Newtonsoft.Json;

/// <summary>
/// The error the strict Newtonsoft converters raise. They exist because Newtonsoft, left to
/// itself, reads <c>"7"</c> or <c>7.9</c> into an <c>int</c>, <c>1</c> into a <c>bool</c> and
/// skips <c>null</c>, where System.Text.Json refuses; both serializers must accept the same JSON.
/// </summary>
internal static class StrictRead
{
    public static JsonSerializationException Mistyped(JsonReader reader, string expected) =>
        new($"Expected {expected} at '{reader.Path}', found {reader.TokenType} {reader.Value}.");
}
