namespace RosSharp.RosBridgeProtocol;

using System.Text.Json;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.RosBridgeClient.Serializers.SystemTextJson;

/// <summary>
/// What only the end that received an <see cref="IncomingMessage"/> may do with it: read a field
/// as the System.Text.Json element it was parsed into, and give back the pooled memory the parse
/// rented. The message's own methods read it; these are for a receive loop that owns the frame
/// (the embedded bridge's), kept apart so that a handler given a message cannot end its life.
/// </summary>
public static class IncomingMessages
{
    /// <summary>
    /// The field <paramref name="field"/> as parsed, over the received frame's UTF-8 bytes and so
    /// valid only until <see cref="Release"/>: a relay passes it on without making text of it.
    /// </summary>
    /// <param name="message">A received message.</param>
    /// <param name="field">The top-level field's name.</param>
    /// <param name="value">The field's element, or <c>default</c>.</param>
    /// <returns>
    /// <c>null</c> when <paramref name="message"/> was not parsed by System.Text.Json (it has no
    /// elements: read its text instead); else whether the field is present.
    /// </returns>
    public static bool? TryGetElement(IncomingMessage message, string field, out JsonElement value)
    {
        if (message is MicrosoftIncomingMessage parsed)
        {
            return parsed.TryGetElement(field, out value);
        }

        value = default;
        return null;
    }

    /// <summary>
    /// Whether <paramref name="message"/>, parsed by System.Text.Json, held Python's bare
    /// <c>NaN</c>, <c>Infinity</c> or <c>-Infinity</c> (what rosbridge reads, and our serializers
    /// write, for a float that is not finite). System.Text.Json reads them as <c>null</c> and
    /// <c>±1e999</c>, so a <c>null</c> in such a message may stand for a NaN.
    /// </summary>
    /// <param name="message">A received message.</param>
    public static bool HadNonFiniteLiterals(IncomingMessage message) => message is MicrosoftIncomingMessage { NonFiniteLiterals: true };

    /// <summary>
    /// Gives back the parser's hold on <paramref name="message"/>: once every hold is given back,
    /// the pooled memory it was parsed into returns to its pool, and nothing of the message, its
    /// payloads or its elements may be read any more. Call it once, when the frame is dispatched;
    /// a message that rented nothing ignores it.
    /// </summary>
    /// <param name="message">A received message whose dispatch is over.</param>
    public static void Release(IncomingMessage message) => message.Release();
}
