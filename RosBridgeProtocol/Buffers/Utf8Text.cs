namespace RosSharp.RosBridgeProtocol.Buffers;

using System;
using System.Text;

/// <summary>Strict UTF-8: text with a bad byte is an error, never a silent U+FFFD.</summary>
internal static class Utf8Text
{
    private static readonly UTF8Encoding Strict = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);

    /// <summary>Whether <paramref name="text"/> is valid UTF-8.</summary>
    public static bool IsValid(ReadOnlySpan<byte> text)
    {
#if NET8_0_OR_GREATER
        return System.Text.Unicode.Utf8.IsValid(text);
#else
        try
        {
            _ = Strict.GetCharCount(text);
            return true;
        }
        catch (DecoderFallbackException)
        {
            return false;
        }
#endif
    }

    /// <summary>The string of <paramref name="text"/>.</summary>
    /// <exception cref="DecoderFallbackException">The bytes are not valid UTF-8.</exception>
    public static string Decode(ReadOnlySpan<byte> text) => text.IsEmpty ? string.Empty : Strict.GetString(text);
}
