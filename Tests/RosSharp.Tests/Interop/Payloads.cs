namespace RosSharp.Tests.Interop;

using System;
using System.Security.Cryptography;

/// <summary>What the interop tests send, mirroring Tests/Interop/payloads.mjs.</summary>
internal static class Payloads
{
    /// <summary>Text outside ASCII: Latin-1 letters, a symbol and CJK characters (three UTF-8 widths).</summary>
    public const string Text = "héllo wörld ✓ 日本語";

    /// <summary>The frame id of the test images, not ASCII either.</summary>
    public const string FrameId = "cámara_✓";

    /// <summary>Width and height of the test images: mono8, so 1 MiB of pixels.</summary>
    public const int ImageSide = 1024;

    /// <summary>The pixels of a test image: byte i is the top byte of i × 2654435761 (mod 2^32), as payloads.mjs makes them.</summary>
    public static byte[] PatternBytes(int length)
    {
        var bytes = new byte[length];
        for (int i = 0; i < length; i++)
        {
            bytes[i] = (byte)(unchecked((uint)i * 2654435761u) >> 24);
        }

        return bytes;
    }

    /// <summary>The SHA-256 of <paramref name="data"/> in lower-case hex, as payloads.mjs reports it.</summary>
    public static string Sha256(byte[] data) => Convert.ToHexString(SHA256.HashData(data)).ToLowerInvariant();
}
