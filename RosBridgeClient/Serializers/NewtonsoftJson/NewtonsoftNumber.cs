namespace RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

using System;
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
        string text = Encoding.UTF8.GetString(literal);
        if (literal.IndexOfAny((byte)'.', (byte)'e', (byte)'E') >= 0)
        {
            return double.Parse(text, NumberStyles.Float, CultureInfo.InvariantCulture);
        }

        // Boxed apart: in one conditional expression the long would become a BigInteger.
        return long.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out long number)
            ? (object)number
            : BigInteger.Parse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture);
    }
}
