namespace RosSharp.RosBridgeClient.Serializers.SystemTextJson;

using System;
using System.Collections.Generic;
using System.Text.Json;

/// <summary>
/// Python's <c>json.dumps</c> writes a float that is NaN or infinite as the bare words
/// <c>NaN</c>, <c>Infinity</c> and <c>-Infinity</c>, which are not JSON. rosbridge maps such
/// floats to <c>null</c> one by one, but on ROS 2 a fixed-size float array (a numpy array) skips
/// that mapping and goes out with the bare words. Newtonsoft.Json reads them; System.Text.Json
/// cannot, so a message it refuses is rewritten — outside strings, <c>NaN</c> as <c>null</c>
/// (read back as NaN) and the infinities as <c>1e999</c> and <c>-1e999</c>, which it reads as
/// infinities — and parsed again.
/// </summary>
internal static class NonFiniteLiterals
{
    private static readonly (byte[] Word, byte[] Json)[] Replacements =
    {
        ("NaN"u8.ToArray(), "null"u8.ToArray()),
        ("Infinity"u8.ToArray(), "1e999"u8.ToArray()),
        ("-Infinity"u8.ToArray(), "-1e999"u8.ToArray()),
    };

    private static readonly byte[] NaN = "NaN"u8.ToArray();
    private static readonly byte[] PositiveInfinity = "Infinity"u8.ToArray();
    private static readonly byte[] NegativeInfinity = "-Infinity"u8.ToArray();

    /// <summary>
    /// Writes a NaN or infinite <paramref name="value"/> as the bare word Python's json reads
    /// (what rosbridge needs: it refuses <c>null</c> in a float field), or as <c>null</c> when
    /// <paramref name="asNull"/> (for a strict-JSON peer).
    /// </summary>
    public static void Write(Utf8JsonWriter writer, double value, bool asNull)
    {
        if (asNull)
        {
            writer.WriteNullValue();
            return;
        }

        // Not JSON, so the writer's own check must be skipped.
        writer.WriteRawValue(double.IsNaN(value) ? NaN : value > 0 ? PositiveInfinity : NegativeInfinity, skipInputValidation: true);
    }

    /// <summary>The text with the bare words replaced, or <c>null</c> when it has none.</summary>
    public static byte[]? Replace(ReadOnlySpan<byte> json)
    {
        List<byte>? rewritten = null;
        bool inString = false;
        for (int i = 0; i < json.Length; i++)
        {
            byte b = json[i];
            if (inString)
            {
                if (b == (byte)'\\')
                {
                    // The escaped character is copied as it is, whatever it is (a quote, above all).
                    rewritten?.Add(b);
                    i++;
                    if (i < json.Length)
                    {
                        rewritten?.Add(json[i]);
                    }

                    continue;
                }

                inString = b != (byte)'"';
            }
            else if (b == (byte)'"')
            {
                inString = true;
            }
            else if (Match(json.Slice(i)) is { } replacement)
            {
                if (rewritten is null)
                {
                    rewritten = new List<byte>(json.Length + 16);
                    for (int j = 0; j < i; j++)
                    {
                        rewritten.Add(json[j]);
                    }
                }

                rewritten.AddRange(replacement.Json);
                i += replacement.Word.Length - 1;
                continue;
            }

            rewritten?.Add(b);
        }

        return rewritten?.ToArray();
    }

    private static (byte[] Word, byte[] Json)? Match(ReadOnlySpan<byte> rest)
    {
        foreach ((byte[] Word, byte[] Json) replacement in Replacements)
        {
            if (rest.StartsWith(replacement.Word))
            {
                return replacement;
            }
        }

        return null;
    }
}
