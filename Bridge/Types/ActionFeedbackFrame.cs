namespace RosSharp.Bridge.Types;

using System;
using System.Text.Json;

/// <summary>
/// Writes the <c>action_feedback</c> frame the bridge relays to a goal's sender,
/// <c>{"op":"action_feedback","id":…,"action":…,"values":…}</c>, byte for byte as the serializer
/// writes an <see cref="RosSharp.RosBridgeClient.Operations.ActionFeedbackMessage"/>, but from the
/// <c>values</c> as parsed in the advertiser's frame (see <see cref="RelayedFrame"/>): feedback is
/// the bulk of an action's traffic (one per step of every goal), and this path made a text copy,
/// a second parse and a conformed text of each before serializing it again.
/// </summary>
internal static class ActionFeedbackFrame
{
    private static readonly byte[] Head = "{\"op\":\"action_feedback\",\"id\":"u8.ToArray();
    private static readonly byte[] Action = ",\"action\":"u8.ToArray();
    private static readonly byte[] Values = ",\"values\":"u8.ToArray();

    /// <summary>The frame with the feedback <paramref name="writeValues"/> writes from <paramref name="values"/>.</summary>
    public static byte[] Write(string id, string action, JsonElement values, Action<Utf8JsonWriter, JsonElement> writeValues) =>
        RelayedFrame.Write(Head, id, Action, action, Values, values, writeValues);
}
