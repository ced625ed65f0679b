namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
using System.Buffers.Text;
using System.Globalization;
using System.Numerics;
using System.Text;

/// <summary>A JSON number as Newtonsoft's reader holds it (FloatParseHandling.Double), for what reads the bytes with System.Text.Json instead.</summary>
internal static class NewtonsoftNumber
{
    /// <summary>
    /// An integer literal (no fraction, no exponent) as a <see cref="long"/>, or a
    /// <see cref="BigInteger"/> beyond it; any other number as a <see cref="double"/>.
    /// </summary>
    public static object Read(ReadOnlySpan<byte> literal)
    {
        bool integer = literal.IndexOfAny((byte)'.', (byte)'e', (byte)'E') < 0;
        // Straight from the bytes where that is certain to give what parsing the text gives (both
        // round correctly); the rest (beyond long, beyond double's range) from the text, as Newtonsoft parses it.
        if (integer && Utf8Parser.TryParse(literal, out long whole, out int used) && used == literal.Length)
        {
            return whole;
        }

        if (!integer && Utf8Parser.TryParse(literal, out double fraction, out used) && used == literal.Length && !double.IsInfinity(fraction))
        {
            return fraction;
        }

        string text = Encoding.UTF8.GetString(literal);
        // Boxed apart, so that neither becomes the other's type.
        return integer
            ? (object)BigInteger.Parse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture)
            : double.Parse(text, NumberStyles.Float, CultureInfo.InvariantCulture);
    }
}
