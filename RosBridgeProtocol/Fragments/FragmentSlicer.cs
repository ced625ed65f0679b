namespace RosSharp.RosBridgeProtocol.Fragments;

using System.Collections.Generic;

/// <summary>
/// Cuts a message's JSON text into the <c>data</c> slices of a <c>fragment</c> series, as
/// rosbridge's fragmentation.py does: consecutive slices of <c>size</c> characters, the last one
/// shorter. Unlike Python, whose JSON text is ASCII, ours may hold characters outside the BMP:
/// a slice boundary never splits such a surrogate pair, because a lone surrogate cannot be
/// written as JSON; the slice it would split grows by one character.
/// </summary>
public static class FragmentSlicer
{
    /// <summary>
    /// The slices of the JSON text <paramref name="utf8Json"/> when it is longer than
    /// <paramref name="size"/> characters, as rosbridge's protocol.py decides; else <c>null</c>:
    /// it goes whole.
    /// </summary>
    public static List<string>? SliceIfLonger(System.ReadOnlySpan<byte> utf8Json, int size)
    {
        // A character takes at least one byte, so a message that short in bytes is short enough.
        if (utf8Json.Length <= size)
        {
            return null;
        }

        string text = System.Text.Encoding.UTF8.GetString(utf8Json);
        return text.Length <= size ? null : Slice(text, size);
    }

    /// <summary>The slices of <paramref name="text"/>, in order; <paramref name="size"/> is at least 1.</summary>
    internal static List<string> Slice(string text, int size)
    {
        var slices = new List<string>((int)((text.Length + (long)size - 1) / size));
        int start = 0;
        while (start < text.Length)
        {
            int end = (int)System.Math.Min(text.Length, (long)start + size);
            if (end < text.Length && char.IsHighSurrogate(text[end - 1]) && char.IsLowSurrogate(text[end]))
            {
                end++;
            }

            slices.Add(text[start..end]);
            start = end;
        }

        return slices;
    }
}
