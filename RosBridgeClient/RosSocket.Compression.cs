namespace RosSharp.RosBridgeClient;

using System;
using RosSharp.RosBridgeClient.Compression;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Serializers;

// Compressed subscriptions: CBOR frames and png messages are unpacked to the JSON text they stand
// for, so everything past this point (serializers, dispatch, handlers) sees one format.
public sealed partial class RosSocket
{
    private static bool IsCompression(string compression) => compression is "none" or "png" or "cbor" or "cbor-raw";

    /// <summary>
    /// Handles one frame as the transport received it. <see cref="Protocols.IProtocol"/> hands over
    /// bytes without the frame's kind, and a transport written for it must keep working, so the kind
    /// is told from the first byte instead: rosbridge's text is a JSON object (<c>{</c>, or
    /// whitespace before it), its binary frames a CBOR map (0xA0–0xBF), which JSON never starts with.
    /// </summary>
    private void ReceiveFrame(byte[] frame)
    {
        if (frame.LongLength > options.MaxMessageSize)
        {
            // The built-in transports refuse these themselves; this bounds a user's IProtocol,
            // after it has read the message, before any parsing.
            log.WarnRepeated("Skipped an oversized message", OversizedMessage.Describe(Uri, frame.LongLength, options.MaxMessageSize));
            return;
        }

        if (!CborToJson.IsCborMap(frame))
        {
            Receive(frame);
            return;
        }

        byte[] json;
        try
        {
            json = CborToJson.Convert(frame);
        }
        catch (FormatException e)
        {
            log.WarnRepeated("Skipped an unreadable binary message", $"Skipped a binary message from the bridge: {e.Message}");
            return;
        }

        Receive(json);
    }

    /// <summary>An op <c>png</c>: a whole message packed into the pixels of a PNG (rosbridge's <c>compression: "png"</c>).</summary>
    private void OnPng(IncomingMessage message)
    {
        string? data = message.GetString("data");
        if (data is null)
        {
            log.WarnRepeated("Skipped a png message without data", "Skipped a png message without a string 'data'.");
            return;
        }

        byte[] json;
        try
        {
            json = PngText.Decode(data, options.MaxMessageSize);
        }
        catch (FormatException e)
        {
            log.WarnRepeated("Skipped an unreadable png message", $"Skipped a png message: {e.Message}");
            return;
        }

        Receive(json);
    }
}
