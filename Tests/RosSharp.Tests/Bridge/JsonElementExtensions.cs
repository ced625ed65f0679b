namespace RosSharp.Tests.Bridge;

using System.Text.Json;

internal static class JsonElementExtensions
{
    /// <summary>The string field <paramref name="name"/>, or <c>null</c> when it is missing or not a string.</summary>
    public static string? Str(this JsonElement element, string name) =>
        element.TryGetProperty(name, out JsonElement value) && value.ValueKind == JsonValueKind.String ? value.GetString() : null;
}
