namespace RosSharp.RosBridgeProtocol;

using System;
using System.Globalization;
using System.Security.Cryptography;
using System.Text;

/// <summary>
/// The MAC of rosbridge's <c>auth</c> operation (the rosauth scheme), computed the same way by a
/// client that proves it knows the secret and by a bridge that checks the proof.
/// </summary>
/// <remarks>
/// The MAC is the lowercase hexadecimal SHA-512 of the UTF-8 text
/// <c>secret + client + dest + rand + t + level + end</c>, where <c>t</c> and <c>end</c> are whole
/// seconds since the Unix epoch written as decimal integers.
/// </remarks>
public static class RosAuthMac
{
    /// <summary>The rosauth MAC of these fields: lowercase hexadecimal SHA-512, 128 characters.</summary>
    /// <param name="secret">The shared secret.</param>
    /// <param name="client">The client's address.</param>
    /// <param name="dest">The bridge's address.</param>
    /// <param name="rand">The random text.</param>
    /// <param name="tSeconds">The request's time, whole seconds since the Unix epoch.</param>
    /// <param name="level">The user level.</param>
    /// <param name="endSeconds">The expiry, whole seconds since the Unix epoch.</param>
    /// <exception cref="ArgumentNullException"><paramref name="secret"/> is <c>null</c>.</exception>
    public static string Compute(string secret, string client, string dest, string rand, long tSeconds, string level, long endSeconds)
    {
        if (secret is null)
        {
            throw new ArgumentNullException(nameof(secret));
        }

        string text = string.Concat(
            secret,
            client,
            dest,
            rand,
            tSeconds.ToString(CultureInfo.InvariantCulture),
            level,
            endSeconds.ToString(CultureInfo.InvariantCulture));
        using var sha = SHA512.Create();
        return ToHex(sha.ComputeHash(Encoding.UTF8.GetBytes(text)));
    }

    /// <summary>Lowercase hexadecimal, two digits a byte, as the MAC and the client's <c>rand</c> are written.</summary>
    internal static string ToHex(byte[] bytes)
    {
        var hex = new StringBuilder(bytes.Length * 2);
        foreach (byte b in bytes)
        {
            hex.Append(b.ToString("x2", CultureInfo.InvariantCulture));
        }

        return hex.ToString();
    }
}
