namespace RosSharp.RosBridgeClient.Serializers;

using System.Text;

/// <summary>
/// Writes a string as a JSON literal the one way both serializers share, so they produce the
/// same bytes: only what JSON requires is escaped (<c>"</c>, <c>\</c> and U+0000–U+001F, the
/// usual short forms where they exist, else <c>\u00xx</c>); every other character, ASCII or not,
/// travels as UTF-8. A lone surrogate, which UTF-8 cannot carry, becomes U+FFFD.
/// </summary>
/// <remarks>
/// The serializers' own escaping differs (System.Text.Json escapes characters outside the BMP,
/// DEL and U+FEFF even with its most relaxed encoder, in upper-case hex; Newtonsoft does not).
/// </remarks>
internal static class JsonStringLiteral
{
    private const string Hex = "0123456789abcdef";

    /// <summary>The JSON literal of <paramref name="value"/>, quotes included.</summary>
    public static string Quote(string value)
    {
        int first = FirstToRewrite(value);
        if (first < 0)
        {
            return "\"" + value + "\"";
        }

        var literal = new StringBuilder(value.Length + 16);
        literal.Append('"').Append(value, 0, first);
        for (int i = first; i < value.Length; i++)
        {
            char c = value[i];
            switch (c)
            {
                case '"':
                    literal.Append("\\\"");
                    break;
                case '\\':
                    literal.Append("\\\\");
                    break;
                case '\b':
                    literal.Append("\\b");
                    break;
                case '\f':
                    literal.Append("\\f");
                    break;
                case '\n':
                    literal.Append("\\n");
                    break;
                case '\r':
                    literal.Append("\\r");
                    break;
                case '\t':
                    literal.Append("\\t");
                    break;
                case < ' ':
                    literal.Append("\\u00").Append(Hex[c >> 4]).Append(Hex[c & 0xF]);
                    break;
                case >= '\uD800' and <= '\uDBFF' when i + 1 < value.Length && char.IsLowSurrogate(value[i + 1]):
                    literal.Append(c).Append(value[++i]);
                    break;
                case >= '\uD800' and <= '\uDFFF':
                    literal.Append('\uFFFD');
                    break;
                default:
                    literal.Append(c);
                    break;
            }
        }

        return literal.Append('"').ToString();
    }

    private static int FirstToRewrite(string value)
    {
        for (int i = 0; i < value.Length; i++)
        {
            char c = value[i];
            if (c < ' ' || c == '"' || c == '\\' || char.IsSurrogate(c))
            {
                return i;
            }
        }

        return -1;
    }
}
